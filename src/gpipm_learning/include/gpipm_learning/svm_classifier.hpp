#pragma once

#include "gpipm_learning/classifier.hpp"
#include "gpipm_learning/standardizer.hpp"
#include "gpipm_learning/svm_model_parts.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gpipm::learning {

// 2^first, 2^(first+step), ..., up to 2^last.
std::vector<double> powers_of_two(int first, int last, int step = 1);

struct SvmOptions {
  // Grid searched for C and gamma (libsvm's guide: C = 2^-5..2^15, gamma = 2^-15..2^3, every other power).
  std::vector<double> c_values = powers_of_two(-5, 15, 2);
  std::vector<double> gamma_values = powers_of_two(-15, 3, 2);
  bool search = true;        // false: use `c` and `gamma` as given
  double c = 1.0;
  double gamma = 0.0;        // <= 0 with search == false means 1 / dimension (libsvm's default)
  int inner_folds = 5;       // stratified folds of the training set that score each grid point
  std::uint64_t seed = 1;    // inner folds, and srand() for libsvm's Platt-scaling folds
  bool standardize = true;   // fit a Standardizer on the training features
  double tolerance = 1e-3;   // libsvm's stopping tolerance (eps)
  double cache_mb = 100.0;
};

struct SvmGridScore {
  double c = 0.0;
  double gamma = 0.0;
  double accuracy = 0.0;  // over the inner folds
};

// Called after each grid point is scored: the point, and how many of `total` points are done.
using SvmGridProgressCallback = std::function<void(const SvmGridScore& score, std::size_t done, std::size_t total)>;

struct SvmFitReport {
  double c = 0.0;
  double gamma = 0.0;
  double inner_accuracy = 0.0;  // of the chosen point; 0 without search
  std::vector<SvmGridScore> grid;
  int support_vectors = 0;
  double seconds = 0.0;
};

// libsvm C-SVC with an RBF kernel exp(-gamma |x1 - x2|^2) on standardised features. C and gamma maximise
// the accuracy over stratified inner folds (ties: the first grid point, C varying slowest); the final model
// is trained on all of `train` with Platt-scaled pairwise probabilities coupled into class probabilities.
// libsvm's own messages are silenced. Not thread-safe: libsvm draws its probability folds with rand().
class SvmClassifier : public Classifier {
 public:
  explicit SvmClassifier(SvmOptions options = {});
  // Rebuilds a trained classifier (e.g. from a model file, see svm_model_file.hpp); predict_proba() then gives
  // exactly the probabilities of the classifier `parts` came from. The report holds C, gamma, the inner
  // accuracy and the support vectors (no grid); a later fit() uses the default SvmOptions. Throws DataError if
  // the parts are inconsistent or not finite.
  explicit SvmClassifier(const SvmModelParts& parts);
  ~SvmClassifier() override;
  SvmClassifier(SvmClassifier&&) noexcept;
  SvmClassifier& operator=(SvmClassifier&&) noexcept;

  std::string name() const override { return "SVM (libsvm RBF)"; }
  // Throws DataError for invalid data (Dataset::validate), fewer than two classes or a class without
  // examples; LearningError if libsvm rejects the parameters (its message included).
  void fit(const Dataset& train) override;
  // The same, with `progress` called after every grid point (not called without a search).
  void fit(const Dataset& train, const SvmGridProgressCallback& progress);
  Eigen::MatrixXd predict_proba(const Eigen::MatrixXd& features) const override;
  bool fitted() const override { return trained_ != nullptr; }
  std::string fit_summary() const override;

  const std::vector<std::string>& class_names() const override { return class_names_; }

  const SvmFitReport& report() const { return report_; }
  // Number of features the model expects; 0 before fit().
  int dimension() const override;
  // The trained model as plain data (for model files); throws LearningError before a successful fit().
  SvmModelParts parts() const;

 private:
  struct Trained;
  SvmOptions options_;
  std::vector<std::string> class_names_;
  SvmFitReport report_;
  std::unique_ptr<Trained> trained_;
};

}  // namespace gpipm::learning
