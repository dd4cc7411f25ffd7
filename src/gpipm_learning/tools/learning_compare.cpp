// Cross-validated comparison of our GP and SVM with scikit-learn's GaussianProcessClassifier (one-vs-rest)
// and SVC(probability=True) on the same folds. For each data set the fold assignment is written to a file,
// our classifiers are evaluated here, bench/learning/compare.py evaluates scikit-learn's on that file and
// prints JSON, and one table of accuracy and negative log predictive probability (NLPP) is printed.
#include "gpipm_learning/cross_validation.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/evaluation_report.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/plots.hpp"
#include "gpipm_learning/svm_classifier.hpp"

#include <gpipm/command_options.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace gpipm::learning;
namespace command_line = gpipm::command_line;
namespace fs = std::filesystem;

namespace {

struct DataSetSpec {
  std::string name;
  std::string file;  // under <data>/classification
  int folds;
  std::string why_folds;
};

// Ten folds where every class has at least ten examples; Glass's smallest class has 9, and digits is
// large enough that five folds (1437-1438 training rows) keep the GP's O(n^3) fits affordable.
const std::vector<DataSetSpec> kDataSets = {
    {"iris", "iris.csv", 10, ""},
    {"wine", "wine_data.csv", 10, ""},
    {"glass", "Glass.csv", 5, "smallest class has 9 examples"},
    {"digits", "digits.csv.gz", 5, "1797 rows"},
};

struct Options {
  std::string data_dir;
  std::vector<std::string> sets = {"iris", "wine", "glass", "digits"};
  std::string work_dir = "learning_compare_out";
  std::string plots_dir;  // empty: <work>/plots
  std::string python = "/usr/bin/python3";
  std::string script;
  bool sklearn = true;
  bool ours_gp = true;
  bool ours_gp_monte_carlo = false;
  bool ours_svm = true;
  std::size_t digits_subsample = 0;  // 0: all rows
  std::uint64_t seed = 1;
  std::map<std::string, int> folds_override;
};

const char* kUsage =
    "usage: learning_compare [options]\n"
    "  --data DIR             shared data folder (default $GPIPM_DATA, else " GPIPM_LEARNING_DATA_DEFAULT ")\n"
    "  --sets a,b,...         data sets among iris,wine,glass,digits (default all)\n"
    "  --folds NAME=K         override the number of folds of one data set (repeatable)\n"
    "  --digits-subsample N   use a stratified subsample of N digits rows (default: all 1797)\n"
    "  --work DIR             fold files, reports and JSON go here (default ./learning_compare_out)\n"
    "  --plots DIR            PNG plots (default WORK/plots)\n"
    "  --seed S               fold seed (default 1)\n"
    "  --python EXE           Python interpreter (default /usr/bin/python3)\n"
    "  --script PATH          compare.py (default $GPIPM_LEARNING_COMPARE_SCRIPT, else the source tree's)\n"
    "  --no-sklearn | --no-gp | --no-svm   leave a method out\n"
    "  --gp-monte-carlo       also our GP with Monte Carlo probabilities (default: softmax of the latent mean)\n";

std::string environment_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : fallback;
}

// --folds NAME=K, each K a whole number of at least 2.
std::map<std::string, int> folds_of(const std::vector<std::string>& values) {
  std::map<std::string, int> folds;
  for (const std::string& v : values) {
    const auto eq = v.find('=');
    std::string k = eq == std::string::npos ? "" : v.substr(eq + 1);
    if (eq == 0 || !command_line::whole_number(2)(k).empty())
      throw command_line::UsageError("--folds expects NAME=K with K at least 2, got '" + v + "'");
    folds[v.substr(0, eq)] = std::stoi(k);
  }
  return folds;
}

Options parse_options(int argc, char** argv) {
  Options o;
  o.data_dir = environment_or("GPIPM_DATA", GPIPM_LEARNING_DATA_DEFAULT);
  o.script = environment_or("GPIPM_LEARNING_COMPARE_SCRIPT", GPIPM_LEARNING_COMPARE_SCRIPT);
  bool no_sklearn = false, no_gp = false, no_svm = false, help = false;
  std::vector<std::string> folds;
  CLI::App app;
  app.set_help_flag();
  app.add_option("--data", o.data_dir);
  app.add_option("--sets", o.sets)->delimiter(',')->allow_extra_args(false);
  app.add_option("--work", o.work_dir);
  app.add_option("--plots", o.plots_dir);
  app.add_option("--python", o.python);
  app.add_option("--script", o.script);
  app.add_flag("--no-sklearn", no_sklearn);
  app.add_flag("--no-gp", no_gp);
  app.add_flag("--gp-monte-carlo", o.ours_gp_monte_carlo);
  app.add_flag("--no-svm", no_svm);
  app.add_option("--seed", o.seed)->check(command_line::whole_number(0));
  app.add_option("--digits-subsample", o.digits_subsample)->check(command_line::whole_number(0));
  app.add_option("--folds", folds)->allow_extra_args(false);
  app.add_flag("-h,--help", help);
  command_line::parse_options(app, argc, argv);
  if (help) throw command_line::UsageError("");
  o.sklearn = !no_sklearn;
  o.ours_gp = !no_gp;
  o.ours_svm = !no_svm;
  o.folds_override = folds_of(folds);
  for (const std::string& s : o.sets) {
    if (std::none_of(kDataSets.begin(), kDataSets.end(), [&](const DataSetSpec& d) { return d.name == s; }))
      throw command_line::UsageError("--sets: unknown data set '" + s + "'");
  }
  if (o.plots_dir.empty()) o.plots_dir = (fs::path(o.work_dir) / "plots").string();
  return o;
}

// Rows of a stratified random subsample of about `target` rows (each class scaled by target / n), ascending.
std::vector<std::size_t> stratified_subsample(const std::vector<int>& labels, std::size_t target, std::uint64_t seed) {
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < labels.size(); ++i) by_class[labels[i]].push_back(i);
  std::mt19937_64 engine(seed);
  std::vector<std::size_t> rows;
  for (auto& [label, members] : by_class) {
    for (std::size_t i = members.size(); i > 1; --i) std::swap(members[i - 1], members[engine() % i]);
    const auto keep = static_cast<std::size_t>(
        std::lround(static_cast<double>(members.size()) * static_cast<double>(target) / static_cast<double>(labels.size())));
    rows.insert(rows.end(), members.begin(), members.begin() + static_cast<std::ptrdiff_t>(std::min(keep, members.size())));
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

struct Score {
  double accuracy = 0.0;
  double nlpp = 0.0;
  double ece = 0.0;
  double seconds = 0.0;
};

struct Row {
  std::string name;
  std::size_t examples = 0;
  int folds = 0;
  std::map<std::string, Score> scores;  // method key -> score
};

const std::vector<std::pair<std::string, std::string>> kMethods = {
    {"ours_gp", "ours GP"}, {"ours_gp_mc", "ours GP (MC)"}, {"ours_svm", "ours SVM"}, {"sklearn_gp_ovr", "sklearn GP (OvR)"}, {"sklearn_svc", "sklearn SVC"}};

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs compare.py on one data set, keeps its JSON output in `json_path` and returns it parsed.
nlohmann::json run_sklearn(const Options& o, const std::string& name, const std::string& data_path,
                       const std::string& folds_path, const std::string& json_path) {
  const std::string command = shell_quote(o.python) + " " + shell_quote(o.script) + " --name " + shell_quote(name) +
                              " --data " + shell_quote(data_path) + " --folds " + shell_quote(folds_path);
  std::cerr << "  running " << command << "\n";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw LearningError("cannot start '" + command + "'");
  std::string output;
  char buffer[4096];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, got);
  const int status = ::pclose(pipe);
  if (status != 0) {
    throw LearningError("'" + command + "' failed (exit status " +
                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  std::ofstream(json_path) << output;
  try {
    return nlohmann::json::parse(output);
  } catch (const nlohmann::json::exception& e) {
    throw FileFormatError(o.script + ": output is not JSON (" + e.what() + "): " + output.substr(0, 200));
  }
}

// scikit-learn's scores from compare.py's JSON; a missing or mistyped field is an error naming the script.
void add_sklearn_scores(const nlohmann::json& json, const std::string& script, const std::string& set,
                        std::size_t examples, Row& row) {
  try {
    const auto rows = json.at("rows").get<std::size_t>();
    if (rows != examples)
      throw LearningError(fmt::format("{} evaluated {} rows of {}, expected {}", script, rows, set, examples));
    for (const char* key : {"sklearn_gp_ovr", "sklearn_svc"}) {
      const nlohmann::json& r = json.at("results").at(key);
      row.scores[key] = {r.at("accuracy").get<double>(), r.at("nlpp").get<double>(), r.at("ece").get<double>(),
                         r.at("seconds").get<double>()};
    }
  } catch (const nlohmann::json::exception& e) {
    throw LearningError(fmt::format("{}: unexpected JSON for {} ({})", script, set, e.what()));
  }
}

Score score_of(const CrossValidationResult& r) {
  return {r.metrics.accuracy, r.metrics.negative_log_predictive_probability, r.metrics.expected_calibration_error,
          r.seconds};
}

CrossValidationResult evaluate(Classifier& classifier, const Dataset& data, const FoldPlan& plan, const std::string& key,
                               const std::string& set, const Options& o) {
  std::cerr << "  " << classifier.name() << ", " << plan.description << "\n";
  const CrossValidationResult r = cross_validate(classifier, data, plan, [&](std::size_t f, const FoldOutcome& out) {
    std::fprintf(stderr, "    fold %zu/%zu: accuracy %.4f, fit %.1f s, %s\n", f + 1, plan.size(), out.accuracy,
                 out.fit_seconds, out.fit_summary.c_str());
  });
  std::ofstream(fs::path(o.work_dir) / (set + "_" + key + ".txt")) << format_cross_validation(r);
  const std::string title = set + ", " + classifier.name();
  write_evaluation_plots(r.metrics, title, (fs::path(o.plots_dir) / (set + "_" + key)).string());
  return r;
}

std::string cell(const Row& row, const std::string& key) {
  const auto it = row.scores.find(key);
  if (it == row.scores.end()) return "-";
  return fmt::format("{:.4f} / {:.3f} / {:.3f}", it->second.accuracy, it->second.nlpp, it->second.ece);
}

void print_table(const std::vector<Row>& rows, const std::vector<DataSetSpec>& specs, const Options& o) {
  std::printf("\nCross-validated comparison, the same folds for every method (fold files in %s).\n",
              o.work_dir.c_str());
  std::printf("Cells: accuracy / NLPP (mean -log p(true class), p clipped at 1e-15) / ECE (10 bins); accuracy from the "
              "most probable class.\n\n");
  std::printf("%-24s", "data set (rows, folds)");
  for (const auto& m : kMethods) std::printf(" | %-22s", m.second.c_str());
  std::printf("\n%s\n", std::string(24 + kMethods.size() * 25, '-').c_str());
  for (const Row& row : rows) {
    const std::string label = row.name + " (" + std::to_string(row.examples) + ", " + std::to_string(row.folds) + "-fold)";
    std::printf("%-24s", label.c_str());
    for (const auto& m : kMethods) std::printf(" | %-22s", cell(row, m.first).c_str());
    std::printf("\n");
  }
  std::printf("\nSeconds (all folds: fitting with hyper-parameter search, and predicting):\n");
  for (const Row& row : rows) {
    std::printf("%-24s", row.name.c_str());
    for (const auto& m : kMethods) {
      const auto it = row.scores.find(m.first);
      if (it == row.scores.end()) std::printf(" | %-22s", "-");
      else std::printf(" | %-22.1f", it->second.seconds);
    }
    std::printf("\n");
  }
  for (const Row& row : rows)
    for (const DataSetSpec& s : specs)
      if (s.name == row.name && !s.why_folds.empty() && row.folds == s.folds)
        std::printf("%s: %d folds (%s)\n", s.name.c_str(), s.folds, s.why_folds.c_str());

  bool all = true, complete = true;
  std::string detail;
  for (const Row& row : rows) {
    const auto gp = row.scores.find("ours_gp"), sk = row.scores.find("sklearn_gp_ovr");
    if (gp == row.scores.end() || sk == row.scores.end()) {
      complete = false;
      continue;
    }
    // Compare correct counts, not rounded fractions.
    const long ours = std::lround(gp->second.accuracy * static_cast<double>(row.examples));
    const long theirs = std::lround(sk->second.accuracy * static_cast<double>(row.examples));
    all = all && ours >= theirs;
    detail += fmt::format("{}{} {} vs {} correct", detail.empty() ? "" : ", ", row.name, ours, theirs);
  }
  if (!complete) {
    std::printf("\n\"Our multi-class GP is at least as accurate as scikit-learn's one-vs-rest GP on every set\": not "
                "decided (a GP result is missing)\n");
  } else {
    std::printf("\n\"Our multi-class GP is at least as accurate as scikit-learn's one-vs-rest GP on every set\": %s (%s)\n",
                all ? "HOLDS" : "DOES NOT HOLD", detail.c_str());
  }
}

// One data set with --folds and --digits-subsample applied; `source_rows` are the rows kept (empty: all).
Dataset load_set(const Options& o, DataSetSpec& spec, std::string& path, std::vector<std::size_t>& source_rows) {
  if (o.folds_override.count(spec.name) != 0) {
    spec.folds = o.folds_override.at(spec.name);
    spec.why_folds.clear();
  }
  path = (fs::path(o.data_dir) / "classification" / spec.file).string();
  if (!fs::exists(path)) throw FileFormatError(path + ": data file not found (set --data or GPIPM_DATA)");
  Dataset data = read_csv_dataset(path);
  if (spec.name == "digits" && o.digits_subsample > 0 && o.digits_subsample < data.size()) {
    source_rows = stratified_subsample(data.labels, o.digits_subsample, o.seed);
    data = data.subset(source_rows);
    data.source = path + " (stratified subsample of " + std::to_string(source_rows.size()) + " rows)";
    spec.why_folds = "subsample of " + std::to_string(source_rows.size()) + " rows";
  }
  std::cerr << spec.name << ": " << data.size() << " rows, " << data.dimension() << " features, "
            << data.num_classes() << " classes\n";
  return data;
}

// Every method asked for on one data set, on the same folds.
Row compare_on(const Options& o, DataSetSpec& spec) {
  std::string path;
  std::vector<std::size_t> source_rows;
  const Dataset data = load_set(o, spec, path, source_rows);
  const FoldPlan plan = stratified_fold_plan(data, spec.folds, o.seed);
  const std::string folds_path = (fs::path(o.work_dir) / (spec.name + ".folds.csv")).string();
  write_fold_assignment(plan, data, folds_path, source_rows);
  Row row;
  row.name = spec.name;
  row.examples = data.size();
  row.folds = spec.folds;
  if (o.ours_gp) {
    GpClassifierModel gp;
    row.scores["ours_gp"] = score_of(evaluate(gp, data, plan, "ours_gp", spec.name, o));
  }
  if (o.ours_gp_monte_carlo) {
    ProbabilityOptions monte_carlo;
    monte_carlo.method = ProbabilityMethod::kMonteCarlo;
    GpClassifierModel gp({}, monte_carlo);
    row.scores["ours_gp_mc"] = score_of(evaluate(gp, data, plan, "ours_gp_mc", spec.name, o));
  }
  if (o.ours_svm) {
    SvmClassifier svm;
    row.scores["ours_svm"] = score_of(evaluate(svm, data, plan, "ours_svm", spec.name, o));
  }
  if (o.sklearn) {
    const nlohmann::json json =
        run_sklearn(o, spec.name, path, folds_path, (fs::path(o.work_dir) / (spec.name + "_sklearn.json")).string());
    add_sklearn_scores(json, o.script, spec.name, data.size(), row);
  }
  return row;
}

int compare(const Options& o) {
  fs::create_directories(o.work_dir);
  fs::create_directories(o.plots_dir);
  if (o.sklearn && !fs::exists(o.script))
    throw LearningError("compare script " + o.script + " not found (use --script or --no-sklearn)");
  std::vector<Row> rows;
  std::vector<DataSetSpec> used;
  for (const DataSetSpec& spec0 : kDataSets) {
    if (std::find(o.sets.begin(), o.sets.end(), spec0.name) == o.sets.end()) continue;
    DataSetSpec spec = spec0;
    rows.push_back(compare_on(o, spec));
    used.push_back(spec);
  }
  print_table(rows, used, o);
  std::printf("Per-method reports: %s/<set>_<method>.txt; plots: %s\n", o.work_dir.c_str(), o.plots_dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return compare(parse_options(argc, argv));
  } catch (const command_line::UsageError& e) {
    if (*e.what() == '\0') {
      std::cout << kUsage;
      return 0;
    }
    std::cerr << "learning_compare: " << e.what() << "\n\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "learning_compare: " << e.what() << "\n";
    return 1;
  }
}
