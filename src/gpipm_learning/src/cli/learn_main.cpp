// gpipm-learn (run as `gpipm learn ...`): train, predict and evaluate classifiers on CSV files of descriptors.
//   gpipm learn train DATA.csv -o MODEL [--classifier gp|svm] [--label-column NAME] [--theta LOG_A2,LOG_B]
//                     [--restarts N] [--quiet]
//   gpipm learn predict MODEL DATA.csv [-o PREDICTIONS.csv] [--label-column NAME|none] [--samples N] [--seed S]
// MODEL is either kind of model file (GP or SVM).
//   gpipm learn evaluate DATA.csv [--classifier gp|svm] [--folds K | --grouped] [--plots DIR]
//   gpipm learn evaluate MODEL DATA.csv [--plots DIR]
//   gpipm learn evaluate --domain NAME=DATA.csv ... [--target NAME] [--classifier gp|svm] [--folds K] [--plots DIR]
#include <gpipm/command_line.hpp>
#include <gpipm/command_options.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_learning/classification_metrics.hpp"
#include "gpipm_learning/classifier_file.hpp"
#include "gpipm_learning/cross_validation.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/domain_evaluation.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/evaluation_report.hpp"
#include "gpipm_learning/gp_classifier.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/grouped_folds.hpp"
#include "gpipm_learning/model_file.hpp"
#include "gpipm_learning/plots.hpp"
#include "gpipm_learning/svm_classifier.hpp"
#include "gpipm_learning/svm_model_file.hpp"

namespace {

using namespace gpipm::learning;

const char* kUsage =
    "usage: gpipm learn train DATA.csv -o MODEL [--classifier gp|svm] [--label-column NAME]\n"
    "                        [--theta LOG_A2,LOG_B] [--restarts N] [--quiet]\n"
    "       gpipm learn predict MODEL DATA.csv [-o PREDICTIONS.csv] [--label-column NAME|none]\n"
    "                        [--probabilities mean|monte_carlo] [--samples N] [--seed S]\n"
    "       gpipm learn evaluate DATA.csv [--classifier gp|svm] [--folds K | --grouped] [--seed S] [--plots DIR]\n"
    "                        [--probabilities mean|monte_carlo]\n"
    "       gpipm learn evaluate MODEL DATA.csv [--probabilities mean|monte_carlo] [--plots DIR]\n"
    "       gpipm learn evaluate --domain NAME=DATA.csv --domain NAME=DATA.csv ... [--target NAME]\n"
    "                        [--classifier gp|svm] [--folds K] [--plots DIR]\n"
    "  train:   fits the multi-class GP classifier (Laplace approximation, RBF kernel; the default) or the SVM\n"
    "           baseline (--classifier svm: libsvm RBF C-SVC with Platt-scaled probabilities) and saves it. The GP's\n"
    "           kernel hyper-parameters are found by maximising the marginal likelihood unless --theta gives them;\n"
    "           the SVM's C and gamma by a grid search over stratified inner folds.\n"
    "  predict: class probabilities, label and confidence per row, as CSV; prints the accuracy when DATA.csv has\n"
    "           labels (--label-column none: DATA.csv has none, every column is a feature). MODEL is a GP or an SVM\n"
    "           model file. For a GP, the softmax of the latent mean (default, well calibrated) or the Monte Carlo average over the latent posterior (--samples, --seed).\n"
    "  evaluate: with one file, stratified K-fold cross-validation (default 5; --grouped leaves one object\n"
    "           instance out per fold, from the file's group column) of the GP or the SVM baseline; with a model\n"
    "           (GP or SVM) and a labelled file, that model on held-out data. Prints accuracy, NLPP, ECE, per-class\n"
    "           rates, the confusion matrix and the reliability bins; --plots DIR writes both as PNG.\n"
    "           With --domain (e.g. sim=SIM.csv real=REAL.csv), accuracy on the target domain (--target, default\n"
    "           real, else the last domain) of: each other domain -> target (trained on all of it), target ->\n"
    "           target (folds of whole groups of the target: leave-one-group-out, or K folds with --folds) and\n"
    "           mixed -> target (every other domain plus the target's training folds), each with a 95 % interval,\n"
    "           per-class recall and the confusion matrix. Classes are the union; the files must have the same\n"
    "           features. --plots DIR: <setting>_confusion.png and _reliability.png per setting.\n"
    "  defaults: --classifier gp, --label-column: a column named type, label, class or target, else the last;\n"
    "           --restarts 3, --probabilities mean, --samples 1000, --seed 20160, --folds 5. Output folders (-o,\n"
    "           --plots) are created when missing, before any work.\n"
    "  dataset: `gpipm learn dataset INPUT... -o DESCRIPTORS.csv --codebook FILE --label CAT|--labels FILE.yaml|\n"
    "           --interactive`: the descriptor CSV from real PCD files and MCAP recordings, segmented and described\n"
    "           as the perception components do (gpipm_perception's gpipm-learn-dataset; --help there).\n";

using gpipm::command_line::UsageError;

struct Options {
  std::vector<std::string> positional, domains;
  std::string target;
  bool folds_given = false;
  std::string output, label_column, theta, classifier = "gp", plots, probabilities = "mean";
  int restarts = -1, samples = 1000, folds = 5;
  bool grouped = false;
  unsigned long long seed = 20160;
  bool quiet = false;
};

Options parse(int argc, char** argv, int first) {
  Options o;
  CLI::App app;
  app.set_help_flag();
  const CLI::Validator whole = gpipm::command_line::whole_number(0);
  app.add_option("-o,--output", o.output);
  app.add_option("--label-column", o.label_column);
  app.add_option("--theta", o.theta);
  app.add_option("--restarts", o.restarts)->check(whole);
  app.add_option("--samples", o.samples)->check(whole);
  app.add_option("--seed", o.seed)->check(whole);
  app.add_flag("--quiet", o.quiet);
  app.add_option("--classifier", o.classifier);
  const CLI::Option* folds = app.add_option("--folds", o.folds)->check(whole);
  app.add_option("--domain", o.domains)->allow_extra_args(false);
  app.add_option("--target", o.target);
  app.add_flag("--grouped", o.grouped);
  app.add_option("--plots", o.plots);
  app.add_option("--probabilities", o.probabilities);
  app.add_option("positional", o.positional);
  gpipm::command_line::parse_options(app, std::vector<std::string>(argv + first, argv + argc));
  o.folds_given = folds->count() > 0;
  return o;
}

RbfHyperparameters parse_theta(const std::string& text) {
  double a = 0, b = 0;
  char comma = 0;
  std::istringstream in(text);
  if (!(in >> a >> comma >> b) || comma != ',' || !(in >> std::ws).eof())
    throw UsageError("--theta expects LOG_A2,LOG_B (two numbers), got '" + text + "'");
  return RbfHyperparameters{a, b};
}

ProbabilityOptions probability_options(const Options& o) {
  ProbabilityOptions p;
  try {
    p.method = parse_probability_method(o.probabilities);
  } catch (const DataError& e) {
    throw UsageError(std::string("--probabilities: ") + e.what());
  }
  p.samples = o.samples;
  p.seed = o.seed;
  return p;
}

int train_gp(const Options& o, const Dataset& data) {
  FitOptions fit;
  if (!o.theta.empty()) {
    fit.optimise = false;
    fit.theta = parse_theta(o.theta);
  }
  if (o.restarts >= 0) fit.search.restarts = o.restarts;
  const auto progress = [&](const HyperparameterProgress& p) {
    if (o.quiet) return;
    std::fprintf(stderr, "  restart %d  iteration %3d  log a^2 = %8.4f  log b = %8.4f  log marginal likelihood = %.6f\n",
                 p.restart, p.iteration, p.theta.log_signal_variance, p.theta.log_length_scale,
                 p.log_marginal_likelihood);
  };
  const GpClassifier model = GpClassifier::fit(data, fit, progress);
  save_model(model, o.output);
  const FitReport& r = model.report();
  for (const auto& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("model: %s\nclasses: %d\ntheta: log a^2 = %.6f, log b = %.6f\nlog marginal likelihood: %.6f\n"
              "evaluations: %d\nseconds: %.3f\n",
              o.output.c_str(), model.num_classes(), r.theta.log_signal_variance, r.theta.log_length_scale,
              r.log_marginal_likelihood, r.evaluations, r.seconds);
  return 0;
}

int train_svm(const Options& o, const Dataset& data) {
  if (!o.theta.empty() || o.restarts >= 0) throw UsageError("--theta and --restarts apply to the GP only");
  SvmClassifier model;
  model.fit(data, [&](const SvmGridScore& g, std::size_t done, std::size_t total) {
    if (o.quiet) return;
    std::fprintf(stderr, "  grid point %3zu/%zu  C = 2^%5.1f  gamma = 2^%5.1f  inner accuracy = %.4f\n", done, total,
                 std::log2(g.c), std::log2(g.gamma), g.accuracy);
  });
  save_svm_model(model, o.output);
  const SvmFitReport& r = model.report();
  std::printf("model: %s\nclasses: %zu\nC: 2^%.1f = %.6g\ngamma: 2^%.1f = %.6g\ninner accuracy: %.6f\n"
              "support vectors: %d\nseconds: %.3f\n",
              o.output.c_str(), model.class_names().size(), std::log2(r.c), r.c, std::log2(r.gamma), r.gamma,
              r.inner_accuracy, r.support_vectors, r.seconds);
  return 0;
}

CsvDatasetOptions csv_options(const Options& o, const std::string& verb) {
  CsvDatasetOptions csv;
  csv.label_column = o.label_column;
  if (verb != "predict" && is_unlabelled(csv))
    throw UsageError(verb + " needs labelled data; --label-column none is for predict only");
  return csv;
}

// The data's features against the model's, naming both files. One short usually means that a file without
// labels had its last column read as the label.
void check_features(const Classifier& model, const std::string& model_path, const Dataset& data) {
  if (data.dimension() == model.dimension()) return;
  std::string message = data.source + " has " + std::to_string(data.dimension()) + " features, but the model " +
                        model_path + " was trained on " + std::to_string(model.dimension());
  if (!data.label_column.empty() && data.dimension() + 1 == model.dimension())
    message += " (" + data.label_column + " of " + data.source +
               " was taken as the label; if the file has no labels, pass --label-column none)";
  throw DataError(message);
}

int train(const Options& o) {
  if (o.positional.size() != 1) throw UsageError("train expects one DATA.csv");
  if (o.output.empty()) throw UsageError("train needs -o MODEL");
  if (o.classifier != "gp" && o.classifier != "svm") {
    throw UsageError("--classifier expects gp or svm, got '" + o.classifier + "'");
  }
  const CsvDatasetOptions csv = csv_options(o, "train");
  gpipm::command_line::prepare_output_file("-o", o.output);
  const Dataset data = read_csv_dataset(o.positional[0], csv);
  std::fprintf(stderr, "training on %zu examples, %d features, %d classes from %s\n", data.size(), data.dimension(),
               data.num_classes(), o.positional[0].c_str());
  return o.classifier == "gp" ? train_gp(o, data) : train_svm(o, data);
}

// Either kind of model file; the probability options only change a GP's predictions.
std::shared_ptr<Classifier> load_any_model(const std::string& path, const Options& o) {
  const ProbabilityOptions p = probability_options(o);
  if (model_file_kind(path) == ModelFileKind::kSvmClassifier && p.method != ProbabilityMethod::kSoftmaxMean) {
    throw UsageError("--probabilities applies to GP models only; " + path + " is an SVM model");
  }
  return load_classifier(path, p);
}

int predict(const Options& o) {
  if (o.positional.size() != 2) throw UsageError("predict expects MODEL DATA.csv");
  if (!o.output.empty()) gpipm::command_line::prepare_output_file("-o", o.output);
  const std::shared_ptr<Classifier> model = load_any_model(o.positional[0], o);
  const std::vector<std::string>& classes = model->class_names();
  const Dataset data = read_csv_dataset(o.positional[1], csv_options(o, "predict"));
  check_features(*model, o.positional[0], data);
  const Eigen::MatrixXd probabilities = model->predict_proba(data.features);
  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output);
    if (!file) throw std::runtime_error("cannot write '" + o.output + "'");
  }
  std::ostream& out = o.output.empty() ? std::cout : file;
  out << "row,label,confidence";
  for (const auto& c : classes) out << ",p_" << c;
  out << "\n";
  std::vector<int> labels(static_cast<size_t>(data.features.rows()));  // unlabelled data has rows but no labels
  for (size_t i = 0; i < labels.size(); ++i) {
    const long r = static_cast<long>(i);
    Eigen::Index best = 0;
    const double confidence = probabilities.row(r).maxCoeff(&best);  // first of equal maxima, as GpClassifier
    labels[i] = static_cast<int>(best);
    out << i << "," << classes[static_cast<size_t>(best)] << "," << confidence;
    for (Eigen::Index c = 0; c < probabilities.cols(); ++c) out << "," << probabilities(r, c);
    out << "\n";
  }
  if (!data.labels.empty()) {
    const std::vector<int> truth = labels_in_model_order(data, classes);
    size_t correct = 0;
    for (size_t i = 0; i < truth.size(); ++i) correct += truth[i] == labels[i];
    std::fprintf(stderr, "accuracy: %.4f (%zu of %zu)\n", static_cast<double>(correct) / truth.size(), correct,
                 truth.size());
  }
  return 0;
}

// The report on stdout, the pictures under --plots (file names from the data file's stem and the classifier).
void report(const ClassificationMetrics& metrics, const std::string& text, const std::string& title,
            const std::string& data_path, const std::string& tag, const Options& o) {
  std::cout << text << std::flush;
  if (o.plots.empty()) return;
  std::string stem = std::filesystem::path(data_path).filename().string();
  stem = stem.substr(0, stem.find('.'));
  const std::filesystem::path prefix = std::filesystem::path(o.plots) / (stem + "_" + tag);
  for (const auto& path : write_evaluation_plots(metrics, title, prefix.string()))
    std::fprintf(stderr, "wrote %s\n", path.c_str());
}

// The classifier that evaluate trains per fold (--classifier, and for the GP --theta, --restarts, --probabilities).
std::unique_ptr<Classifier> make_classifier(const Options& o) {
  if (o.classifier == "svm") return std::make_unique<SvmClassifier>();
  if (o.classifier != "gp") throw UsageError("--classifier expects gp or svm, got '" + o.classifier + "'");
  FitOptions fit;
  if (!o.theta.empty()) {
    fit.optimise = false;
    fit.theta = parse_theta(o.theta);
  }
  if (o.restarts >= 0) fit.search.restarts = o.restarts;
  return std::make_unique<GpClassifierModel>(fit, probability_options(o));
}

// --domain NAME=FILE, read with the label options.
Domain read_domain(const std::string& spec, const CsvDatasetOptions& csv) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw UsageError("--domain expects NAME=DATA.csv, got '" + spec + "'");
  return {spec.substr(0, eq), read_csv_dataset(spec.substr(eq + 1), csv)};
}

// The target named by --target, else the domain "real", else the last one.
const Domain& target_domain(const std::vector<Domain>& domains, const std::string& wanted) {
  std::string names;
  for (const Domain& d : domains) {
    if (d.name == (wanted.empty() ? "real" : wanted)) return d;
    names += (names.empty() ? "" : ", ") + d.name;
  }
  if (wanted.empty()) return domains.back();
  throw UsageError("--target '" + wanted + "' names no --domain (given: " + names + ")");
}

int evaluate_by_domain(const Options& o, const CsvDatasetOptions& csv) {
  if (!o.positional.empty())
    throw UsageError("evaluate --domain takes no DATA.csv or MODEL; give every file as --domain NAME=DATA.csv");
  if (o.grouped) throw UsageError("evaluate --domain always groups the target's folds; --grouped is for one file");
  std::vector<Domain> read;
  for (const std::string& spec : o.domains) read.push_back(read_domain(spec, csv));
  const std::vector<Domain> domains = align_domains(std::move(read));
  const Domain& target = target_domain(domains, o.target);
  const FoldPlan plan = o.folds_given ? grouped_k_fold_plan(target.data, o.folds) : grouped_fold_plan(target.data);
  const std::unique_ptr<Classifier> classifier = make_classifier(o);
  std::fprintf(stderr, "%s, target %s (%s, %zu examples): %s; %zu classes over %zu domains\n",
               classifier->name().c_str(), target.name.c_str(), target.data.source.c_str(), target.data.size(),
               plan.description.c_str(), target.data.class_names.size(), domains.size());
  const DomainEvaluation e = evaluate_domains(*classifier, domains, target.name, plan,
                                              [&](const std::string& setting, std::size_t f, std::size_t n, double s) {
    if (!o.quiet) std::fprintf(stderr, "  %s: fit %zu/%zu, %.2f s\n", setting.c_str(), f + 1, n, s);
  });
  std::cout << format_domain_evaluation(e) << std::flush;
  if (o.plots.empty()) return 0;
  for (const DomainSetting& s : e.settings) {
    std::string tag = s.name;
    tag.replace(tag.find("->"), 2, "_to_");
    const std::string prefix = (std::filesystem::path(o.plots) / tag).string();
    for (const auto& path : write_evaluation_plots(s.metrics, e.classifier + ", " + s.name, prefix))
      std::fprintf(stderr, "wrote %s\n", path.c_str());
  }
  return 0;
}

int evaluate(const Options& o) {
  const CsvDatasetOptions csv = csv_options(o, "evaluate");
  if (!o.plots.empty()) gpipm::command_line::prepare_output_dir("--plots", o.plots);
  if (!o.domains.empty()) return evaluate_by_domain(o, csv);
  if (o.positional.size() == 2) {  // a trained model on held-out data
    const std::shared_ptr<Classifier> model = load_any_model(o.positional[0], o);
    const Dataset data = read_csv_dataset(o.positional[1], csv);
    if (data.labels.empty()) throw UsageError(o.positional[1] + " has no labels to evaluate against");
    check_features(*model, o.positional[0], data);
    const ClassificationMetrics m = evaluate_probabilities(
        model->predict_proba(data.features), labels_in_model_order(data, model->class_names()), model->class_names());
    report(m, model->name() + " model " + o.positional[0] + " on " + o.positional[1] + "\n" + format_metrics(m),
           model->name() + ", held out", o.positional[1], "model", o);
    return 0;
  }
  if (!o.target.empty()) throw UsageError("--target applies to evaluate --domain only");
  if (o.positional.size() != 1) throw UsageError("evaluate expects DATA.csv, or MODEL DATA.csv");
  const Dataset data = read_csv_dataset(o.positional[0], csv);
  const std::unique_ptr<Classifier> classifier = make_classifier(o);
  const FoldPlan plan = o.grouped ? grouped_fold_plan(data) : stratified_fold_plan(data, o.folds, o.seed);
  std::fprintf(stderr, "%s on %zu examples, %d features, %d classes from %s: %s\n", classifier->name().c_str(),
               data.size(), data.dimension(), data.num_classes(), o.positional[0].c_str(), plan.description.c_str());
  const CrossValidationResult r = cross_validate(*classifier, data, plan, [&](std::size_t f, const FoldOutcome& out) {
    if (!o.quiet)
      std::fprintf(stderr, "  %s (%zu/%zu): accuracy %.4f, fit %.2f s, %s\n", out.name.c_str(), f + 1, plan.size(),
                   out.accuracy, out.fit_seconds, out.fit_summary.c_str());
  });
  report(r.metrics, format_cross_validation(r), classifier->name() + ", " + plan.description, o.positional[0],
         o.classifier, o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string verb = argv[1];
  try {
    for (int i = 2; i < argc; ++i)
      if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
        std::cout << kUsage;
        return 0;
      }
    const Options o = parse(argc, argv, 2);
    if (verb == "train") return train(o);
    if (verb == "predict") return predict(o);
    if (verb == "evaluate") return evaluate(o);
    throw UsageError("unknown verb '" + verb + "'");
  } catch (const UsageError& e) {
    std::cerr << "gpipm learn: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm learn " << verb << ": " << e.what() << "\n";
    return 1;
  }
}
