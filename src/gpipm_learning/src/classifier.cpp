#include "gpipm_learning/classifier.hpp"

#include "gpipm_learning/errors.hpp"

namespace gpipm::learning {

std::vector<int> labels_in_model_order(const Dataset& data, const std::vector<std::string>& model_classes) {
  const std::string source = data.source.empty() ? std::string("training data") : data.source;
  std::vector<int> index_in_model(data.class_names.size(), -1);
  for (std::size_t c = 0; c < data.class_names.size(); ++c)
    for (std::size_t k = 0; k < model_classes.size(); ++k)
      if (data.class_names[c] == model_classes[k]) index_in_model[c] = static_cast<int>(k);
  std::vector<int> out;
  out.reserve(data.labels.size());
  for (std::size_t i = 0; i < data.labels.size(); ++i) {
    const int label = data.labels[i];
    if (label < 0 || static_cast<std::size_t>(label) >= data.class_names.size()) {
      throw DataError(source + ": label of example " + std::to_string(i) + " is " + std::to_string(label) +
                      ", outside [0, " + std::to_string(data.class_names.size()) + ")");
    }
    if (index_in_model[static_cast<std::size_t>(label)] < 0) {
      throw DataError(source + ": example " + std::to_string(i) + " has class '" +
                      data.class_names[static_cast<std::size_t>(label)] + "', which the model was not trained on (it knows " +
                      std::to_string(model_classes.size()) + " classes)");
    }
    out.push_back(index_in_model[static_cast<std::size_t>(label)]);
  }
  return out;
}

}  // namespace gpipm::learning
