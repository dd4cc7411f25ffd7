#pragma once
// Learning from the operator within one sorting session. When the operator refuses to sort an object into a
// wrong bin and names its category, the robot (1) takes the operator's word for that object from then on and
// (2) adds the view's descriptor with that label to the GP's training set and updates the GP
// (gpipm_learning/classifier_update.hpp), so that later cycles recognise with the updated model. The scene
// model's fused beliefs hold the old model's views, which would outvote the new model for many cycles; so after
// an update a track's belief is fused from the views the newest model classified (observe), where it has any.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gpipm_scene/class_belief.hpp"
#include "gpipm_sorting/policy.hpp"
#include "gpipm_sorting/recogniser.hpp"

namespace gpipm::sorting {

// Per object of `recognition`, its track (0: none), from the scene model's `track_of_object` (per observation
// object) and make_observation's `kept` (observation object -> recognised object).
std::vector<int> tracks_of_recognised(const Recognition& recognition, const std::vector<std::size_t>& kept,
                                      const std::vector<int>& track_of_object);

class SessionLearning {
 public:
  // `bins` are the session's classes (parallel to the beliefs); `enabled` false: the operator never corrects.
  SessionLearning(const Recogniser& recogniser, std::vector<std::string> bins, bool enabled,
                  double probability_floor = 1e-3);

  // The recogniser of the next cycle: the session's own until the first update, then the updated one.
  const Recogniser& recogniser() const { return updated_ ? *updated_ : base_; }
  // The operator refuses sorting an object of `true_category` into `bin` when corrections are on, the bin is
  // wrong and the true category is one of the bins (an object of a category without a bin cannot be corrected).
  bool refuses(const std::string& bin, const std::string& true_category) const;
  // Records the operator's `category` for the track and learns the view of it in `recognition` (the objects of
  // the cycle's view, `track_of_object` their tracks as tracks_of_recognised gives them). Returns what was learnt, for the cycle report; a GP
  // update that fails is reported there, not thrown (the session goes on with the model it had).
  std::string correct(int track_id, const std::string& category, const Recognition& recognition,
                      const std::vector<int>& track_of_object);
  // The cycle's view as the current recogniser classified it (`track_of_object`: each object's track, 0: none).
  void observe(const Recognition& recognition, const std::vector<int>& track_of_object);
  // A track the operator named: its belief becomes that class (the operator's word over the classifier's). Else,
  // after an update, the belief fused from the updated model's views of it, if it has any.
  bool told(int track_id) const { return told_.count(track_id) > 0; }
  void apply(TrackView& view) const;
  int corrections() const { return corrections_; }
  int views_learnt() const { return views_learnt_; }

 private:
  std::string learn(const Eigen::VectorXd& code, const std::string& category);

  const Recogniser& base_;
  std::vector<std::string> bins_;
  bool enabled_ = false;
  std::unique_ptr<Recogniser> updated_;
  std::map<int, int> told_;  // track id -> bin index
  double floor_;
  std::map<int, scene::ClassBelief> since_update_;  // per track, the views of the newest model
  int corrections_ = 0, views_learnt_ = 0;
};

}  // namespace gpipm::sorting
