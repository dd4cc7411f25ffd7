#pragma once

#include <gtest/gtest.h>

#include "gpipm_learning/dataset.hpp"
#include "gpipm_learning/errors.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace gpipm::learning::test {

// Folder with the shared real data: $GPIPM_DATA, else ../shared/data next to the workspace.
std::string data_dir();
// Path of a file under data_dir()/classification, or "" if it does not exist.
std::string classification_file(const std::string& name);

// Iris with features standardised by the population std (the golden-value setup).
struct StandardisedSet {
  Eigen::MatrixXd x;
  std::vector<int> labels;
  int num_classes = 0;
};
StandardisedSet standardised(const Dataset& data);

// Random Gaussian clusters: n points in d dimensions, labels i % classes, cluster centres `spread` apart.
Dataset random_clusters(int n, int d, int classes, double spread, std::uint64_t seed);

// Dense reference: -1/2 f'K^-1 f + log p(y|f) - 1/2 log|I + K W| with the nC x nC block-diagonal prior
// covariance and W = diag(pi) - Pi Pi' (for tests only; O((nC)^3)).
double dense_log_marginal_likelihood(const Eigen::MatrixXd& kernel, const Eigen::MatrixXd& targets,
                                     const Eigen::MatrixXd& f);

// A unique temporary file path for this test process.
std::string temp_path(const std::string& name);
// A whole file as text ("" when it cannot be read), and text written as a whole file.
std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);

// Runs f and expects a DataError whose message contains `fragment`.
template <typename F>
void expect_data_error(F&& f, const std::string& fragment) {
  try {
    f();
    FAIL() << "expected DataError containing '" << fragment << "'";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace gpipm::learning::test
