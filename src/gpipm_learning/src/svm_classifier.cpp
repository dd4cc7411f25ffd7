#include "gpipm_learning/svm_classifier.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/stratified_folds.hpp"
#include "libsvm_handles.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

namespace gpipm::learning {

std::vector<double> powers_of_two(int first, int last, int step) {
  if (step < 1) throw DataError("powers_of_two: step must be positive, got " + std::to_string(step));
  std::vector<double> values;
  for (int e = first; e <= last; e += step) values.push_back(std::ldexp(1.0, e));
  return values;
}

struct SvmClassifier::Trained {
  Standardizer standardizer;
  // The training set of a model trained here (its support vectors point into these nodes; declared before the
  // model, so it outlives it). Empty for a rebuilt model, which owns its support vectors.
  std::optional<detail::LibsvmProblem> problem;
  detail::LibsvmModel model;
  std::vector<int> column_class;  // libsvm's probability column k -> our class index

  explicit Trained(Standardizer s) : standardizer(std::move(s)) {}
};

SvmClassifier::SvmClassifier(SvmOptions options) : options_(std::move(options)) {}
SvmClassifier::~SvmClassifier() = default;
SvmClassifier::SvmClassifier(SvmClassifier&&) noexcept = default;
SvmClassifier& SvmClassifier::operator=(SvmClassifier&&) noexcept = default;

namespace {

std::string source_of(const Dataset& d) { return d.source.empty() ? std::string("training data") : d.source; }

void check_grid(const std::vector<double>& values, const char* name) {
  if (values.empty()) throw DataError(std::string("SvmClassifier: the grid of ") + name + " values is empty");
  for (double v : values) {
    if (!std::isfinite(v) || v <= 0.0) {
      throw DataError(std::string("SvmClassifier: grid value ") + name + " = " + std::to_string(v) +
                      " is not a positive number");
    }
  }
}

// One split of the training set for scoring a grid point.
struct InnerFold {
  std::unique_ptr<detail::LibsvmProblem> train;
  Eigen::MatrixXd test_x;
  std::vector<int> test_labels;
};

// At least two classes, each with examples.
void check_training_set(const Dataset& train) {
  train.validate();
  if (train.num_classes() < 2) {
    throw DataError(source_of(train) + ": need at least two classes, got " + std::to_string(train.num_classes()));
  }
  const std::vector<std::size_t> counts = train.class_counts();
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] == 0) {
      throw DataError(source_of(train) + ": class '" + train.class_names[c] + "' (index " + std::to_string(c) +
                      ") has no training examples; remove it from the class names or add examples");
    }
  }
}

void check_search_options(const SvmOptions& options, const Dataset& train) {
  check_grid(options.c_values, "C");
  check_grid(options.gamma_values, "gamma");
  if (options.inner_folds < 2) {
    throw DataError("SvmClassifier: need at least 2 inner folds, got " + std::to_string(options.inner_folds));
  }
  if (std::min<int>(options.inner_folds, static_cast<int>(train.size())) < 2)
    throw DataError(source_of(train) + ": too few examples (" + std::to_string(train.size()) + ") for a grid search");
}

// The rows of x (standardised features) and their labels.
void take_rows(const Eigen::MatrixXd& x, const std::vector<int>& labels, const std::vector<std::size_t>& rows,
               Eigen::MatrixXd& out_x, std::vector<int>& out_labels) {
  out_x.resize(static_cast<Eigen::Index>(rows.size()), x.cols());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out_x.row(static_cast<Eigen::Index>(r)) = x.row(static_cast<Eigen::Index>(rows[r]));
    out_labels.push_back(labels[rows[r]]);
  }
}

// Stratified inner folds of the training set (at most one per example).
std::vector<InnerFold> inner_folds(const Eigen::MatrixXd& x, const Dataset& train, const SvmOptions& options) {
  const int k = std::min<int>(options.inner_folds, static_cast<int>(train.size()));
  std::vector<InnerFold> folds;
  for (const std::vector<std::size_t>& test_rows : stratified_folds(train.labels, k, options.seed)) {
    InnerFold f;
    Eigen::MatrixXd train_x;
    std::vector<int> train_labels;
    take_rows(x, train.labels, complement_indices(train.size(), test_rows), train_x, train_labels);
    f.train = std::make_unique<detail::LibsvmProblem>(train_x, train_labels);
    take_rows(x, train.labels, test_rows, f.test_x, f.test_labels);
    folds.push_back(std::move(f));
  }
  return folds;
}

// Test points of all folds predicted right by the models trained on the rest with parameters p.
std::size_t correct_over_folds(const std::vector<InnerFold>& folds, const svm_parameter& p) {
  std::vector<svm_node> nodes;
  std::size_t correct = 0;
  for (const InnerFold& f : folds) {
    const detail::LibsvmModel m = detail::train_libsvm(*f.train, p, "SvmClassifier grid search");
    for (Eigen::Index i = 0; i < f.test_x.rows(); ++i) {
      detail::fill_nodes(f.test_x.row(i), nodes);
      correct += static_cast<int>(svm_predict(m.get(), nodes.data())) == f.test_labels[static_cast<std::size_t>(i)];
    }
  }
  return correct;
}

// C and gamma of the best inner-fold accuracy (strict: ties keep the earlier grid point); every grid point's score
// goes into the report.
void search_grid(const Eigen::MatrixXd& x, const Dataset& train, const SvmOptions& options,
                 const SvmGridProgressCallback& progress, SvmFitReport& report, double& best_c, double& best_gamma) {
  check_search_options(options, train);
  const std::vector<InnerFold> folds = inner_folds(x, train, options);
  const std::size_t grid_size = options.c_values.size() * options.gamma_values.size();
  double best_accuracy = -1.0;
  for (double c : options.c_values) {
    for (double gamma : options.gamma_values) {
      const svm_parameter p = detail::rbf_parameters(c, gamma, false, options.tolerance, options.cache_mb);
      const double accuracy =
          static_cast<double>(correct_over_folds(folds, p)) / static_cast<double>(train.size());
      report.grid.push_back({c, gamma, accuracy});
      if (progress) progress(report.grid.back(), report.grid.size(), grid_size);
      if (accuracy > best_accuracy) {
        best_accuracy = accuracy;
        best_c = c;
        best_gamma = gamma;
      }
    }
  }
  report.inner_accuracy = best_accuracy;
}

}  // namespace

void SvmClassifier::fit(const Dataset& train) { fit(train, SvmGridProgressCallback()); }

void SvmClassifier::fit(const Dataset& train, const SvmGridProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  trained_.reset();  // a failed fit must not leave the previous model in place
  report_ = {};
  check_training_set(train);
  Standardizer standardizer =
      options_.standardize
          ? Standardizer::fit(train.features)
          : Standardizer(Eigen::VectorXd::Zero(train.dimension()), Eigen::VectorXd::Ones(train.dimension()));
  const Eigen::MatrixXd x = standardizer.transform(train.features);
  double best_c = options_.c;
  double best_gamma = options_.gamma > 0.0 ? options_.gamma : 1.0 / train.dimension();
  if (options_.search) {
    search_grid(x, train, options_, progress, report_, best_c, best_gamma);
  } else if (!std::isfinite(best_c) || best_c <= 0.0 || !std::isfinite(best_gamma)) {
    throw DataError("SvmClassifier: C = " + std::to_string(best_c) + " and gamma = " + std::to_string(best_gamma) +
                    " must be positive numbers");
  }
  auto trained = std::make_unique<Trained>(std::move(standardizer));
  trained->problem.emplace(x, train.labels);
  // libsvm's Platt scaling splits the data with rand(); seeding it makes the probabilities reproducible.
  std::srand(static_cast<unsigned>(options_.seed));
  trained->model = detail::train_libsvm(
      *trained->problem, detail::rbf_parameters(best_c, best_gamma, true, options_.tolerance, options_.cache_mb),
      "SvmClassifier::fit (" + source_of(train) + ")");
  if (svm_check_probability_model(trained->model.get()) == 0) {
    throw LearningError("SvmClassifier::fit (" + source_of(train) + "): libsvm built no probability model");
  }
  const int nr_class = svm_get_nr_class(trained->model.get());
  trained->column_class.resize(static_cast<std::size_t>(nr_class));
  svm_get_labels(trained->model.get(), trained->column_class.data());
  report_.c = best_c;
  report_.gamma = best_gamma;
  report_.support_vectors = svm_get_nr_sv(trained->model.get());
  class_names_ = train.class_names;
  trained_ = std::move(trained);
  report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Eigen::MatrixXd SvmClassifier::predict_proba(const Eigen::MatrixXd& features) const {
  if (!trained_) throw LearningError("SvmClassifier: predict_proba() before a successful fit()");
  if (features.cols() != trained_->standardizer.dimension()) {
    throw DataError("SvmClassifier::predict_proba: test points have " + std::to_string(features.cols()) +
                    " features, the model was trained on " + std::to_string(trained_->standardizer.dimension()));
  }
  for (Eigen::Index i = 0; i < features.rows(); ++i)
    for (Eigen::Index j = 0; j < features.cols(); ++j)
      if (!std::isfinite(features(i, j))) {
        throw DataError("SvmClassifier::predict_proba: feature " + std::to_string(j) + " of test point " +
                        std::to_string(i) + " is not finite");
      }
  const Eigen::MatrixXd x = trained_->standardizer.transform(features);
  const std::size_t nr_class = trained_->column_class.size();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(x.rows(), static_cast<Eigen::Index>(class_names_.size()));
  std::vector<svm_node> nodes;
  std::vector<double> estimates(nr_class);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    detail::fill_nodes(x.row(i), nodes);
    svm_predict_probability(trained_->model.get(), nodes.data(), estimates.data());
    for (std::size_t k = 0; k < nr_class; ++k) out(i, trained_->column_class[k]) = estimates[k];
    out.row(i) /= out.row(i).sum();  // pairwise coupling sums to 1 up to rounding
  }
  return out;
}

namespace {

void check_finite(const Eigen::Ref<const Eigen::MatrixXd>& values, const char* what) {
  if (!values.allFinite()) throw DataError(std::string("SvmClassifier: the ") + what + " are not all finite");
}

// Everything build_libsvm_model relies on, so a damaged model file cannot make libsvm read out of bounds.
void check_parts(const SvmModelParts& parts) {
  const auto fail = [](const std::string& what) { throw DataError("SvmClassifier: inconsistent model parts: " + what); };
  const int classes = static_cast<int>(parts.class_names.size());
  if (classes < 2) fail(std::to_string(classes) + " class names, need at least 2");
  if (!std::isfinite(parts.c) || parts.c <= 0.0) fail("C = " + std::to_string(parts.c) + " is not a positive number");
  if (!std::isfinite(parts.gamma) || parts.gamma <= 0.0) {
    fail("gamma = " + std::to_string(parts.gamma) + " is not a positive number");
  }
  const int d = parts.standardizer.dimension();
  if (d < 1) fail("the standardiser has no features");
  const int k = static_cast<int>(parts.libsvm_classes.size());
  if (k < 2 || k > classes) {
    fail(std::to_string(k) + " libsvm classes for " + std::to_string(classes) + " class names");
  }
  std::set<int> seen;
  for (int c : parts.libsvm_classes) {
    if (c < 0 || c >= classes || !seen.insert(c).second) {
      fail("libsvm class " + std::to_string(c) + " is out of range or repeated");
    }
  }
  if (static_cast<int>(parts.support_vector_counts.size()) != k) {
    fail(std::to_string(parts.support_vector_counts.size()) + " support vector counts for " + std::to_string(k) +
         " libsvm classes");
  }
  long total = 0;
  for (int count : parts.support_vector_counts) {
    if (count < 0) fail("negative support vector count " + std::to_string(count));
    total += count;
  }
  const Eigen::Index l = parts.support_vectors.rows();
  if (l < 1 || total != l) {
    fail(std::to_string(l) + " support vectors, but the per-class counts add up to " + std::to_string(total));
  }
  if (parts.support_vectors.cols() != d) {
    fail("support vectors have " + std::to_string(parts.support_vectors.cols()) + " features, the standardiser " +
         std::to_string(d));
  }
  if (parts.dual_coefficients.rows() != l || parts.dual_coefficients.cols() != k - 1) {
    fail("dual coefficients are " + std::to_string(parts.dual_coefficients.rows()) + " x " +
         std::to_string(parts.dual_coefficients.cols()) + ", expected " + std::to_string(l) + " x " +
         std::to_string(k - 1));
  }
  const Eigen::Index pairs = k * (k - 1) / 2;
  if (parts.rho.size() != pairs || parts.platt_a.size() != pairs || parts.platt_b.size() != pairs) {
    fail("rho, probA and probB need " + std::to_string(pairs) + " values each (one per pair of classes), got " +
         std::to_string(parts.rho.size()) + ", " + std::to_string(parts.platt_a.size()) + " and " +
         std::to_string(parts.platt_b.size()));
  }
  check_finite(parts.support_vectors, "support vectors");
  check_finite(parts.dual_coefficients, "dual coefficients");
  check_finite(parts.rho, "rho values");
  check_finite(parts.platt_a, "Platt A values");
  check_finite(parts.platt_b, "Platt B values");
}

}  // namespace

SvmClassifier::SvmClassifier(const SvmModelParts& parts) {
  check_parts(parts);
  auto trained = std::make_unique<Trained>(parts.standardizer);
  trained->model = detail::build_libsvm_model(
      parts, detail::rbf_parameters(parts.c, parts.gamma, true, options_.tolerance, options_.cache_mb));
  trained->column_class = parts.libsvm_classes;
  class_names_ = parts.class_names;
  report_.c = parts.c;
  report_.gamma = parts.gamma;
  report_.inner_accuracy = parts.inner_accuracy;
  report_.support_vectors = static_cast<int>(parts.support_vectors.rows());
  trained_ = std::move(trained);
}

int SvmClassifier::dimension() const { return trained_ ? trained_->standardizer.dimension() : 0; }

SvmModelParts SvmClassifier::parts() const {
  if (!trained_) throw LearningError("SvmClassifier: parts() before a successful fit()");
  SvmModelParts parts;
  parts.class_names = class_names_;
  parts.standardizer = trained_->standardizer;
  parts.c = report_.c;
  parts.gamma = report_.gamma;
  parts.inner_accuracy = report_.inner_accuracy;
  detail::copy_libsvm_model(*trained_->model, trained_->standardizer.dimension(), parts);
  return parts;
}

std::string SvmClassifier::fit_summary() const {
  if (!trained_) return {};
  char line[200];
  std::snprintf(line, sizeof line, "C = 2^%.1f, gamma = 2^%.1f, inner accuracy %.4f, %d support vectors, %.2f s",
                std::log2(report_.c), std::log2(report_.gamma), report_.inner_accuracy, report_.support_vectors,
                report_.seconds);
  return line;
}

}  // namespace gpipm::learning
