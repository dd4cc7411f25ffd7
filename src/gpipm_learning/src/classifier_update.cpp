#include "gpipm_learning/classifier_update.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <chrono>
#include <string>

namespace gpipm::learning {

namespace {

std::vector<int> class_indices(const std::vector<std::string>& known, const std::vector<std::string>& classes) {
  std::vector<int> out;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const auto it = std::find(known.begin(), known.end(), classes[i]);
    if (it == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw DataError("update_classifier: added example " + std::to_string(i) + " is labelled '" + classes[i] +
                      "', a class the model does not know (it knows " + list + ")");
    }
    out.push_back(static_cast<int>(it - known.begin()));
  }
  return out;
}

void check_added(const GpClassifier& model, const Eigen::MatrixXd& features, const std::vector<std::string>& classes) {
  if (static_cast<std::size_t>(features.rows()) != classes.size()) {
    throw DataError("update_classifier: " + std::to_string(features.rows()) + " added examples but " +
                    std::to_string(classes.size()) + " labels");
  }
  if (features.cols() != model.dimension()) {
    throw DataError("update_classifier: added examples have " + std::to_string(features.cols()) +
                    " features, the model has " + std::to_string(model.dimension()));
  }
  for (Eigen::Index i = 0; i < features.rows(); ++i)
    if (!features.row(i).allFinite())
      throw DataError("update_classifier: added example " + std::to_string(i) + " has a non-finite feature");
}

}  // namespace

GpClassifier update_classifier(const GpClassifier& model, const Eigen::MatrixXd& features,
                               const std::vector<std::string>& classes, const LaplaceOptions& options,
                               UpdateReport* report) {
  const auto start = std::chrono::steady_clock::now();
  check_added(model, features, classes);
  const std::vector<int> added_labels = class_indices(model.class_names(), classes);
  const Eigen::Index n = model.standardized_inputs().rows(), m = features.rows(), C = model.num_classes();

  Eigen::MatrixXd inputs(n + m, model.dimension());
  inputs << model.standardized_inputs(), model.standardizer().transform(features);
  std::vector<int> labels = model.labels();
  labels.insert(labels.end(), added_labels.begin(), added_labels.end());
  Eigen::MatrixXd k = rbf_kernel(squared_distances(inputs), model.theta());
  k.diagonal().array() += model.jitter();
  const Eigen::MatrixXd y = one_hot(labels, static_cast<int>(C));

  // At the old mode dPsi/df = 0, so a = y - pi there; a zero row for each new example puts its latent at
  // K*' a_old, the old model's predicted mean.
  Eigen::MatrixXd initial_a = Eigen::MatrixXd::Zero(n + m, C);
  initial_a.topRows(n) = one_hot(model.labels(), static_cast<int>(C)) - softmax_rows(model.latent_mode());
  LaplaceOptions laplace = options;
  laplace.jitter = model.jitter();
  LaplaceMode mode = find_laplace_mode(k, y, laplace, &initial_a);
  if (report != nullptr) {
    report->added = static_cast<int>(m);
    report->newton_iterations = mode.iterations;
    report->factorizations = mode.factorizations;
  }
  GpClassifier updated(model.standardizer(), std::move(inputs), std::move(labels), model.class_names(), model.theta(),
                       model.jitter(), std::move(mode));
  if (report != nullptr)
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return updated;
}

}  // namespace gpipm::learning
