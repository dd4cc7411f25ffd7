#include "gpipm_learning/classifier_file.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/model_file.hpp"
#include "gpipm_learning/svm_model_file.hpp"
#include "model_reader.hpp"

namespace gpipm::learning {

ModelFileKind model_file_kind(const std::string& path) {
  const std::string kind = detail::read_model_kind(path);
  if (kind == detail::kGpClassifierKind) return ModelFileKind::kGpClassifier;
  if (kind == detail::kSvmClassifierKind) return ModelFileKind::kSvmClassifier;
  throw FileFormatError(path + ":1: unknown model kind '" + kind.substr(0, 60) + "' (this library reads " +
                        detail::kGpClassifierKind + " and " + detail::kSvmClassifierKind + ")");
}

std::shared_ptr<Classifier> load_classifier(const std::string& path, const ProbabilityOptions& gp_probabilities) {
  switch (model_file_kind(path)) {
    case ModelFileKind::kGpClassifier:
      return std::make_shared<GpClassifierModel>(GpClassifierModel::from_trained(load_model(path), gp_probabilities));
    case ModelFileKind::kSvmClassifier:
      return std::make_shared<SvmClassifier>(load_svm_model(path));
  }
  throw FileFormatError(path + ": unknown model kind");  // not reached: every kind is handled above
}

}  // namespace gpipm::learning
