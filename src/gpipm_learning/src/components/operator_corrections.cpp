#include "operator_corrections.hpp"

#include <filesystem>
#include <stdexcept>

#include "gpipm_learning/classifier_update.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/model_file.hpp"

namespace gpipm::learning {

namespace msg = gpipm_interfaces::msg;

namespace {

constexpr std::size_t kViewsKept = 8;  // a correction comes a cycle or two after its view

int64_t stamp_key(const builtin_interfaces::msg::Time& t) { return int64_t{t.sec} * 1000000000 + t.nanosec; }

}  // namespace

std::string updated_model_path(const std::string& model_path) {
  std::filesystem::path p(model_path);
  const std::string stem = p.extension() == ".gpm" ? p.stem().string() : p.filename().string();
  return (p.parent_path() / (stem + ".updated.gpm")).string();
}

OperatorCorrections::OperatorCorrections(const std::string& model_path, const std::string& updated_path)
    : updated_path_(updated_path.empty() ? updated_model_path(model_path) : updated_path) {
  std::error_code ec;
  if (updated_path_ == model_path || std::filesystem::equivalent(updated_path_, model_path, ec))
    throw std::invalid_argument("parameter updated_model: " + updated_path_ + " is the model file itself; the "
                                "original is never overwritten, name another file");
}

void OperatorCorrections::remember(const msg::ObjectDescriptors& view) {
  views_[stamp_key(view.header.stamp)] = view;
  while (views_.size() > kViewsKept) views_.erase(views_.begin());
}

GpClassifier OperatorCorrections::learn(const GpClassifier& model, const msg::ClassHypotheses& labels) const {
  const int64_t key = stamp_key(labels.header.stamp);
  const auto view = views_.find(key);
  if (view == views_.end())
    throw LearningError("labelled view at " + std::to_string(key) + " ns is not among the last " +
                        std::to_string(kViewsKept) + " views classified");
  Eigen::MatrixXd x(static_cast<Eigen::Index>(labels.hypotheses.size()), model.dimension());
  std::vector<std::string> classes;
  for (const msg::ClassHypothesis& h : labels.hypotheses) {
    const msg::ObjectDescriptor* found = nullptr;
    for (const auto& d : view->second.descriptors)
      if (d.object_id == h.object_id) found = &d;
    if (found == nullptr || static_cast<int>(found->values.size()) != model.dimension())
      throw LearningError("labelled object " + std::to_string(h.object_id) + " has no descriptor of " +
                          std::to_string(model.dimension()) + " values in the view at " + std::to_string(key) + " ns");
    const Eigen::Index row = static_cast<Eigen::Index>(classes.size());
    for (int j = 0; j < model.dimension(); ++j) x(row, j) = found->values[static_cast<std::size_t>(j)];
    classes.push_back(h.label);
  }
  GpClassifier updated = update_classifier(model, x, classes);
  // Written aside and renamed: a reader (or a crash) never sees half a model.
  const std::string partial = updated_path_ + ".partial";
  save_model(updated, partial);
  std::error_code ec;
  std::filesystem::rename(partial, updated_path_, ec);
  if (ec) throw FileFormatError("cannot rename " + partial + " to " + updated_path_ + ": " + ec.message());
  return updated;
}

}  // namespace gpipm::learning
