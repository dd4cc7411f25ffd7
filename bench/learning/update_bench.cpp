// The operator's update of the GP (gpipm_learning/classifier_update.hpp) against a full refit with the same
// fixed hyper-parameters: a model of N views (a shuffled sample of DESCRIPTORS.csv) takes M more views.
//   learning_update_bench DESCRIPTORS.csv [--views N] [--added M] [--model MODEL.gpm] [--repeat R]
// theta comes from MODEL.gpm (e.g. the model `gpipm learn train` wrote for this data), else from a search on a
// 300-view sample. Times are the best of R runs (default 3). The last stdout line is "result key=value ...".
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "gpipm_learning/classifier_update.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/gp_classifier.hpp"
#include "gpipm_learning/model_file.hpp"

using namespace gpipm::learning;
using Clock = std::chrono::steady_clock;

namespace {

double best_seconds(int repeat, const std::function<void()>& run) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const auto start = Clock::now();
    run();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
  }
  return best;
}

RbfHyperparameters choose_theta(const std::string& model_path, const Dataset& base) {
  if (!model_path.empty()) return load_model(model_path).theta();
  std::vector<std::size_t> rows(std::min<std::size_t>(300, base.size()));
  std::iota(rows.begin(), rows.end(), 0);
  return GpClassifier::fit(base.subset(rows)).theta();
}

}  // namespace

int main(int argc, char** argv) {
  std::string csv, model_path;
  std::size_t views = 1000, added = 3;
  int repeat = 3;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::runtime_error("option " + a + " needs a value");
        return argv[++i];
      };
      if (a == "--views") views = std::stoul(value());
      else if (a == "--added") added = std::stoul(value());
      else if (a == "--model") model_path = value();
      else if (a == "--repeat") repeat = std::max(1, std::stoi(value()));
      else if (csv.empty() && a[0] != '-') csv = a;
      else throw std::runtime_error("unknown argument " + a);
    }
    if (csv.empty()) throw std::runtime_error("usage: learning_update_bench DESCRIPTORS.csv [--views N] [--added M] "
                                              "[--model MODEL.gpm] [--repeat R]");
    const Dataset all = read_csv_dataset(csv);
    if (all.size() < views + added)
      throw std::runtime_error(csv + " has " + std::to_string(all.size()) + " views, need --views + --added = " +
                               std::to_string(views + added));
    std::vector<std::size_t> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937_64(7));
    const Dataset base_raw = all.subset({order.begin(), order.begin() + static_cast<long>(views)});
    const Dataset extra = all.subset({order.begin() + static_cast<long>(views), order.begin() + static_cast<long>(views + added)});
    FitOptions fixed;
    fixed.optimise = false;
    fixed.theta = choose_theta(model_path, base_raw);
    const GpClassifier base = GpClassifier::fit(base_raw, fixed);
    std::vector<std::string> names;
    for (int l : extra.labels) names.push_back(extra.class_names[static_cast<std::size_t>(l)]);
    std::fprintf(stderr, "model of %zu views, %d classes, %d features; adding %zu\n", views, base.num_classes(),
                 base.dimension(), added);

    UpdateReport report;
    GpClassifier updated = base;
    const double update_s = best_seconds(repeat, [&] { updated = update_classifier(base, extra.features, names, {}, &report); });
    // The refit solves the same problem: the union in the old standardised coordinates, theta fixed, cold start.
    Dataset union_set = base_raw;
    union_set.features = updated.standardized_inputs();
    union_set.labels = updated.labels();
    union_set.groups.clear();
    fixed.standardize = false;
    GpClassifier refit = base;
    const double refit_s = best_seconds(repeat, [&] { refit = GpClassifier::fit(union_set, fixed); });
    const double diff = (updated.predict(all.features).probabilities -
                         refit.predict(base.standardizer().transform(all.features)).probabilities).cwiseAbs().maxCoeff();
    std::printf("result views=%zu added=%zu classes=%d features=%d update_s=%.3f update_newton=%d update_factorizations=%d "
                "refit_s=%.3f refit_newton=%d max_probability_difference=%.2e\n",
                views, added, base.num_classes(), base.dimension(), update_s, report.newton_iterations,
                report.factorizations, refit_s, refit.report().newton_iterations, diff);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "learning_update_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
