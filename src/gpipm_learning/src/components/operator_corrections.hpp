#pragma once
// What the ObjectClassifier learns from the operator. It remembers the descriptors of the last views it
// classified, by stamp; a label sent afterwards on `labelled` (a ClassHypotheses whose header stamp is the view's,
// each hypothesis an object id of that view and the operator's label) finds the descriptor it is about, the GP is
// updated with it (classifier_update.hpp: theta kept, mode search warm-started) and saved beside the original
// model, which is never overwritten.
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>

#include <cstdint>
#include <map>
#include <string>

#include "gpipm_learning/gp_classifier.hpp"

namespace gpipm::learning {

// objects.gpm -> objects.updated.gpm (any other name: NAME.updated.gpm).
std::string updated_model_path(const std::string& model_path);

class OperatorCorrections {
 public:
  // `updated_path` empty: updated_model_path(model_path). Throws std::invalid_argument naming the parameter
  // `updated_model` if it is the original model file.
  OperatorCorrections(const std::string& model_path, const std::string& updated_path);
  void remember(const gpipm_interfaces::msg::ObjectDescriptors& view);
  // `model` trained further on the labelled objects, saved to updated_path(). Throws LearningError when the view
  // or an object is no longer remembered (naming the stamp and the id), for a label the model does not know, or
  // when the file cannot be written.
  GpClassifier learn(const GpClassifier& model, const gpipm_interfaces::msg::ClassHypotheses& labels) const;
  const std::string& updated_path() const { return updated_path_; }

 private:
  std::string updated_path_;
  std::map<int64_t, gpipm_interfaces::msg::ObjectDescriptors> views_;  // by stamp, the last few
};

}  // namespace gpipm::learning
