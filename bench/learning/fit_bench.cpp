// Our side of the fit benchmark: the multi-class GP fitted with its hyper-parameter search on TRAIN.csv and
// evaluated on TEST.csv (files written by digits256.py, or any labelled CSV that read_csv_dataset accepts).
//   learning_fit_bench TRAIN.csv TEST.csv [--quiet]
// Progress (one line per optimiser iteration) goes to stderr unless --quiet; the last line on stdout is one
// "result key=value ..." line for fit_run.sh.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <thread>

#include "gpipm_learning/classification_metrics.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/gp_classifier.hpp"

// OpenBLAS's kernel name, if OpenBLAS is the BLAS in this process.
extern "C" char* openblas_get_corename(void) __attribute__((weak));

using namespace gpipm::learning;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  bool quiet = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quiet") == 0) quiet = true;
    else files.emplace_back(argv[i]);
  }
  if (files.size() != 2) {
    std::fprintf(stderr, "usage: learning_fit_bench TRAIN.csv TEST.csv [--quiet]\n");
    return 2;
  }
  try {
    const Dataset train = read_csv_dataset(files[0]);
    const Dataset test = read_csv_dataset(files[1]);
    std::fprintf(stderr, "gpipm_learning: fitting %zu x %d, %d classes (shared RBF kernel, Laplace)\n", train.size(),
                 train.dimension(), train.num_classes());
    const auto start = Clock::now();
    const GpClassifier model = GpClassifier::fit(train, {}, [quiet](const HyperparameterProgress& p) {
      if (!quiet)
        std::fprintf(stderr, "  restart %d iteration %2d theta (%8.4f, %8.4f) lml %.6f\n", p.restart, p.iteration,
                     p.theta.log_signal_variance, p.theta.log_length_scale, p.log_marginal_likelihood);
    });
    const double fit_s = std::chrono::duration<double>(Clock::now() - start).count();
    const auto t1 = Clock::now();
    const Prediction p = model.predict(test.features);
    const double predict_s = std::chrono::duration<double>(Clock::now() - t1).count();
    const ClassificationMetrics m = evaluate_probabilities(p.probabilities, model.model_labels(test), model.class_names());
    const char* kernel = openblas_get_corename != nullptr ? openblas_get_corename() : nullptr;
    std::printf("result fit_s=%.3f predict_s=%.3f accuracy=%.4f nlpp=%.4f evaluations=%d log_signal_variance=%.4f "
                "log_length_scale=%.4f hardware_threads=%u blas_kernel=%s\n",
                fit_s, predict_s, m.accuracy, m.negative_log_predictive_probability, model.report().evaluations,
                model.theta().log_signal_variance, model.theta().log_length_scale, std::thread::hardware_concurrency(),
                kernel != nullptr ? kernel : "unknown");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "learning_fit_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
