// Times a fit with hyper-parameter optimisation, and prediction, on random data of the benchmark's shape:
//   bench_fit [n=500] [d=256] [classes=10] [held_out=n] [--quiet] [--save-data PREFIX]
// Training and held-out points are drawn from the same Gaussian clusters (training points first, so the
// training set does not depend on held_out). Progress goes to stdout unless --quiet; the last line is
// always one "result key=value ..." line for scripts. --save-data writes PREFIX_train.csv and
// PREFIX_test.csv (features, then the label index; no header) so that a peer can fit the same data.
#include "gpipm_learning/gp_classifier.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

// OpenBLAS's kernel name, if OpenBLAS is the BLAS in this process.
extern "C" char* openblas_get_corename(void) __attribute__((weak));

using namespace gpipm_learning;

namespace {

double accuracy(const Prediction& p, const std::vector<int>& labels) {
  int correct = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) correct += p.labels[i] == labels[i];
  return labels.empty() ? 0.0 : static_cast<double>(correct) / static_cast<double>(labels.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> numbers;
  bool quiet = false;
  std::string save_prefix;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quiet") == 0) {
      quiet = true;
    } else if (std::strcmp(argv[i], "--save-data") == 0) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_fit: --save-data needs a path prefix\n");
        return 2;
      }
      save_prefix = argv[++i];
    } else {
      char* end = nullptr;
      const long v = std::strtol(argv[i], &end, 10);
      if (end == argv[i] || *end != '\0' || v < 1) {
        std::fprintf(stderr, "bench_fit: argument %d ('%s') is not a positive integer\n"
                             "usage: bench_fit [n=500] [d=256] [classes=10] [held_out=n] [--quiet] [--save-data PREFIX]\n",
                     i, argv[i]);
        return 2;
      }
      numbers.push_back(static_cast<int>(v));
    }
  }
  const int n = numbers.size() > 0 ? numbers[0] : 500;
  const int d = numbers.size() > 1 ? numbers[1] : 256;
  const int classes = numbers.size() > 2 ? numbers[2] : 10;
  const int held_out = numbers.size() > 3 ? numbers[3] : n;
  if (classes < 2 || n < classes) {
    std::fprintf(stderr, "bench_fit: need classes >= 2 and n >= classes (got n=%d, classes=%d)\n", n, classes);
    return 2;
  }

  std::mt19937_64 engine(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd centres(classes, d);
  for (int c = 0; c < classes; ++c)
    for (int j = 0; j < d; ++j) centres(c, j) = 0.3 * normal(engine);
  auto draw = [&](int count, Dataset& out) {
    out.features.resize(count, d);
    for (int i = 0; i < count; ++i) {
      out.labels.push_back(i % classes);
      for (int j = 0; j < d; ++j) out.features(i, j) = centres(i % classes, j) + normal(engine);
    }
    for (int c = 0; c < classes; ++c) out.class_names.push_back("c" + std::to_string(c));
  };
  Dataset train, test;
  draw(n, train);
  draw(held_out, test);
  if (!save_prefix.empty()) {
    for (const auto& [set, suffix] : {std::pair<const Dataset*, const char*>{&train, "_train.csv"}, {&test, "_test.csv"}}) {
      const std::string path = save_prefix + suffix;
      std::FILE* out = std::fopen(path.c_str(), "w");
      if (out == nullptr) {
        std::fprintf(stderr, "bench_fit: cannot write %s\n", path.c_str());
        return 1;
      }
      for (Eigen::Index i = 0; i < set->features.rows(); ++i) {
        for (Eigen::Index j = 0; j < set->features.cols(); ++j) std::fprintf(out, "%.17g,", set->features(i, j));
        std::fprintf(out, "%d\n", set->labels[static_cast<std::size_t>(i)]);
      }
      if (std::fclose(out) != 0) {
        std::fprintf(stderr, "bench_fit: error writing %s\n", path.c_str());
        return 1;
      }
    }
  }

  const auto start = std::chrono::steady_clock::now();
  const GpClassifier model = GpClassifier::fit(train, {}, [quiet](const HyperparameterProgress& p) {
    if (quiet) return;
    std::printf("  restart %d iteration %2d theta (%8.4f, %8.4f) lml %.6f\n", p.restart, p.iteration,
                p.theta.log_signal_variance, p.theta.log_length_scale, p.log_marginal_likelihood);
    std::fflush(stdout);
  });
  const double fit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto t1 = std::chrono::steady_clock::now();
  const Prediction on_test = model.predict(test.features);
  const double predict_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const Prediction on_train = model.predict(train.features);

  const char* kernel = openblas_get_corename != nullptr ? openblas_get_corename() : "unknown";
  std::printf("result n=%d d=%d classes=%d held_out=%d fit_s=%.3f evaluations=%d lml=%.6f log_signal_variance=%.4f "
              "log_length_scale=%.4f predict_s=%.3f train_accuracy=%.4f test_accuracy=%.4f hardware_threads=%u "
              "blas_kernel=%s\n",
              n, d, classes, held_out, fit_s, model.report().evaluations, model.report().log_marginal_likelihood,
              model.theta().log_signal_variance, model.theta().log_length_scale, predict_s,
              accuracy(on_train, train.labels), accuracy(on_test, test.labels), std::thread::hardware_concurrency(),
              kernel != nullptr ? kernel : "unknown");
  return 0;
}
