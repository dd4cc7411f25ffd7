#include "gpipm_sorting/session_learning.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "gpipm_learning/classifier_update.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"

namespace gpipm::sorting {

namespace gl = gpipm::learning;

std::vector<int> tracks_of_recognised(const Recognition& recognition, const std::vector<std::size_t>& kept,
                                      const std::vector<int>& track_of_object) {
  std::vector<int> tracks(recognition.objects.size(), 0);
  for (std::size_t k = 0; k < kept.size() && k < track_of_object.size(); ++k)
    if (kept[k] < tracks.size()) tracks[kept[k]] = track_of_object[k];
  return tracks;
}

SessionLearning::SessionLearning(const Recogniser& recogniser, std::vector<std::string> bins, bool enabled,
                                 double probability_floor)
    : base_(recogniser), bins_(std::move(bins)), enabled_(enabled), floor_(probability_floor) {}

bool SessionLearning::refuses(const std::string& bin, const std::string& true_category) const {
  return enabled_ && bin != true_category && std::find(bins_.begin(), bins_.end(), true_category) != bins_.end();
}

void SessionLearning::observe(const Recognition& recognition, const std::vector<int>& track_of_object) {
  if (!updated_) return;  // the scene model's fusion is the whole story
  for (std::size_t k = 0; k < track_of_object.size() && k < recognition.objects.size(); ++k) {
    if (track_of_object[k] == 0) continue;
    const Eigen::VectorXd& p = recognition.objects[k].probabilities;
    since_update_[track_of_object[k]].fuse(std::vector<double>(p.data(), p.data() + p.size()), floor_);
  }
}

void SessionLearning::apply(TrackView& view) const {
  const int id = static_cast<int>(view.track_id);
  if (const auto it = told_.find(id); it != told_.end()) {
    view.belief = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(bins_.size()));
    view.belief(it->second) = 1.0;
  } else if (const auto fresh = since_update_.find(id); fresh != since_update_.end()) {
    const std::vector<double>& b = fresh->second.probabilities();
    view.belief = Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
  }
}

std::string SessionLearning::correct(int track_id, const std::string& category, const Recognition& recognition,
                                     const std::vector<int>& track_of_object) {
  const auto bin = std::find(bins_.begin(), bins_.end(), category);
  told_[track_id] = static_cast<int>(bin - bins_.begin());
  ++corrections_;
  for (std::size_t k = 0; k < track_of_object.size() && k < recognition.objects.size(); ++k)
    if (track_of_object[k] == track_id) return learn(recognition.objects[k].code, category);
  return "nothing learnt: the object was not in this cycle's view";
}

std::string SessionLearning::learn(const Eigen::VectorXd& code, const std::string& category) {
  const auto* gp = dynamic_cast<const gl::GpClassifierModel*>(recogniser().classifier().get());
  if (gp == nullptr) return "nothing learnt: the " + recogniser().classifier()->name() + " is not updated online";
  try {
    gl::UpdateReport report;
    gl::GpClassifier updated = gl::update_classifier(gp->model(), code.transpose(), {category}, {}, &report);
    const std::size_t views = updated.labels().size();
    auto model = std::make_shared<gl::GpClassifierModel>(
        gl::GpClassifierModel::from_trained(std::move(updated), gp->probability_options()));
    updated_ = std::make_unique<Recogniser>(recogniser().with_classifier(std::move(model)));
    since_update_.clear();  // views of the previous model
    ++views_learnt_;
    char line[160];
    std::snprintf(line, sizeof line, "learnt a view of %s: GP of %zu views, %d Newton iterations, %.0f ms",
                  category.c_str(), views, report.newton_iterations, 1000.0 * report.seconds);
    return line;
  } catch (const std::exception& e) {
    return std::string("nothing learnt: ") + e.what();
  }
}

}  // namespace gpipm::sorting
