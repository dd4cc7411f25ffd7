#include "test_support.hpp"

#include "gpipm_learning/laplace_mode.hpp"
#include "gpipm_learning/standardizer.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <random>

namespace gpipm::learning::test {

std::string data_dir() {
  const char* env = std::getenv("GPIPM_DATA");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(GPIPM_LEARNING_DEFAULT_DATA);
}

std::string classification_file(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(data_dir()) / "classification" / name;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

StandardisedSet standardised(const Dataset& data) {
  StandardisedSet s;
  s.x = Standardizer::fit(data.features).transform(data.features);
  s.labels = data.labels;
  s.num_classes = data.num_classes();
  return s;
}

Dataset random_clusters(int n, int d, int classes, double spread, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd centres(classes, d);
  for (int c = 0; c < classes; ++c)
    for (int j = 0; j < d; ++j) centres(c, j) = spread * normal(engine);
  Dataset data;
  data.features.resize(n, d);
  for (int i = 0; i < n; ++i) {
    data.labels.push_back(i % classes);
    for (int j = 0; j < d; ++j) data.features(i, j) = centres(i % classes, j) + normal(engine);
  }
  for (int c = 0; c < classes; ++c) data.class_names.push_back("class_" + std::to_string(c));
  data.source = "random clusters";
  return data;
}

double dense_log_marginal_likelihood(const Eigen::MatrixXd& kernel, const Eigen::MatrixXd& targets,
                                     const Eigen::MatrixXd& f) {
  const Eigen::Index n = targets.rows(), C = targets.cols(), N = n * C;
  Eigen::MatrixXd big_k = Eigen::MatrixXd::Zero(N, N);
  for (Eigen::Index c = 0; c < C; ++c) big_k.block(c * n, c * n, n, n) = kernel;
  const Eigen::MatrixXd pi = softmax_rows(f);
  Eigen::MatrixXd big_pi = Eigen::MatrixXd::Zero(N, n);
  Eigen::VectorXd pi_vec(N), f_vec(N), y_vec(N);
  for (Eigen::Index c = 0; c < C; ++c)
    for (Eigen::Index i = 0; i < n; ++i) {
      big_pi(c * n + i, i) = pi(i, c);
      pi_vec(c * n + i) = pi(i, c);
      f_vec(c * n + i) = f(i, c);
      y_vec(c * n + i) = targets(i, c);
    }
  const Eigen::MatrixXd w = Eigen::MatrixXd(pi_vec.asDiagonal()) - big_pi * big_pi.transpose();
  const Eigen::VectorXd k_inv_f = big_k.llt().solve(f_vec);
  double log_lik = y_vec.dot(f_vec);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double m = f.row(i).maxCoeff();
    log_lik -= m + std::log((f.row(i).array() - m).exp().sum());
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd::Identity(N, N) + big_k * w);
  const double log_det = lu.matrixLU().diagonal().cwiseAbs().array().log().sum();
  return -0.5 * f_vec.dot(k_inv_f) + log_lik - 0.5 * log_det;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("gpipm_learning_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace gpipm::learning::test
