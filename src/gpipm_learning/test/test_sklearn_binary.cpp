#include "test_support.hpp"

#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace gpipm::learning;

namespace {

// With two classes the softmax model with signal variance a^2 equals the binary logistic model on
// g = f_1 - f_0, whose prior has variance 2 a^2 (and jitter 2 * jitter). Its theta in scikit-learn is
// (log 2a^2, log b); since log 2a^2 = log 2 + log a^2 the gradients agree component by component.
struct Reference {
  double lml, d0, d1;
};

bool python_has_sklearn() { return std::system("/usr/bin/python3 -c 'import sklearn' >/dev/null 2>&1") == 0; }

std::vector<Reference> sklearn_reference(const Eigen::MatrixXd& x, const std::vector<int>& labels, const RbfHyperparameters& theta) {
  const std::string csv = test::temp_path("binary.csv");
  {
    std::ofstream out(csv);
    out.precision(17);
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      for (Eigen::Index j = 0; j < x.cols(); ++j) out << x(i, j) << ",";
      out << labels[static_cast<std::size_t>(i)] << "\n";
    }
  }
  char args[128];
  std::snprintf(args, sizeof(args), " %.17g %.17g", theta.log_signal_variance + std::log(2.0), theta.log_length_scale);
  const std::string command = std::string("/usr/bin/python3 ") + GPIPM_LEARNING_SCRIPTS + "/sklearn_binary_lml.py " + csv + args;
  FILE* pipe = popen(command.c_str(), "r");
  std::vector<Reference> out;
  if (pipe == nullptr) return out;
  Reference r{};
  while (std::fscanf(pipe, "%lf %lf %lf", &r.lml, &r.d0, &r.d1) == 3) out.push_back(r);
  pclose(pipe);
  std::filesystem::remove(csv);
  return out;
}

void compare(const Eigen::MatrixXd& x, const std::vector<int>& labels, const RbfHyperparameters& theta, const char* what) {
  LaplaceOptions options;
  options.jitter = 0.0;  // scikit-learn adds none
  LaplaceMarginalLikelihood ours(x, labels, 2, options);
  const MarginalLikelihoodValue v = ours.evaluate(theta);
  const std::vector<Reference> ref = sklearn_reference(x, labels, theta);
  ASSERT_EQ(ref.size(), 2u) << "the scikit-learn script failed";
  std::printf("%s theta (%.6f, %.6f)\n  ours            %.12f [%.12f, %.12f]\n  sklearn         %.12f [%.12f, %.12f]\n"
              "  sklearn (mode)  %.12f [%.12f, %.12f]\n",
              what, theta.log_signal_variance, theta.log_length_scale, v.log_marginal_likelihood, v.gradient(0),
              v.gradient(1), ref[0].lml, ref[0].d0, ref[0].d1, ref[1].lml, ref[1].d0, ref[1].d1);
  EXPECT_NEAR(v.log_marginal_likelihood, ref[1].lml, 1e-6);
  EXPECT_NEAR(v.gradient(0), ref[1].d0, 1e-6);
  EXPECT_NEAR(v.gradient(1), ref[1].d1, 1e-6);
  // The jitter 1e-8 default moves the value far less than the tolerance.
  LaplaceMarginalLikelihood jittered(x, labels, 2);
  EXPECT_NEAR(jittered.evaluate(theta).log_marginal_likelihood, ref[1].lml, 1e-6);
}

TEST(SklearnBinary, TwoClassSoftmaxEqualsBinaryLogistic) {
  if (!python_has_sklearn()) GTEST_SKIP() << "/usr/bin/python3 has no sklearn (apt-get install python3-sklearn)";
  const Dataset random = test::random_clusters(40, 3, 2, 0.8, 51);
  compare(random.features, random.labels, {0.0, 0.0}, "random");
  compare(random.features, random.labels, {1.5, 0.7}, "random");
  const std::string path = test::classification_file("iris.csv");
  if (path.empty()) GTEST_SKIP() << "iris.csv not found under " << test::data_dir() << " (set GPIPM_DATA)";
  // versicolor vs virginica (the overlapping pair), standardised over those 100 rows.
  const Dataset iris = read_csv_dataset(path);
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < iris.size(); ++i)
    if (iris.labels[i] > 0) rows.push_back(i);
  Dataset pair = iris.subset(rows);
  for (int& l : pair.labels) l -= 1;
  pair.class_names = {"versicolor", "virginica"};
  const auto set = test::standardised(pair);
  compare(set.x, set.labels, {0.0, 0.0}, "iris versicolor/virginica");
  compare(set.x, set.labels, {std::log(4.0), std::log(2.0)}, "iris versicolor/virginica");
}

}  // namespace
