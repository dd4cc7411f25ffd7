#include "coordinator_messages.hpp"

namespace gpipm::sorting {

namespace msg = gpipm_interfaces::msg;

namespace {

TrackView track_view(const msg::ObjectTrack& t) {
  TrackView v;
  v.track_id = t.track_id;
  v.position = {t.position.x, t.position.y, t.position.z};
  v.belief = Eigen::Map<const Eigen::VectorXd>(t.belief.data(), static_cast<Eigen::Index>(t.belief.size()));
  return v;
}

msg::ClassHypothesis hypothesis(const msg::ObjectTrack& t, const TrackView& v) {
  msg::ClassHypothesis h;
  h.object_id = t.track_id;
  h.class_names = t.class_names;
  h.probabilities = t.belief;
  h.confidence = v.confidence();
  if (v.label() >= 0 && static_cast<std::size_t>(v.label()) < t.class_names.size())
    h.label = t.class_names[static_cast<std::size_t>(v.label())];
  return h;
}

}  // namespace

TableView table_view(const msg::SceneState& s, const std::function<bool(std::uint32_t)>& leave_out) {
  TableView view;
  for (const auto& t : s.tracks) {
    view.positions[t.track_id] = t.position;
    const bool on_table = t.status == msg::ObjectTrack::STATUS_PRESENT ||
                          t.status == msg::ObjectTrack::STATUS_INVESTIGATING ||
                          t.status == msg::ObjectTrack::STATUS_MOVED;
    if (!on_table || t.belief.empty() || leave_out(t.track_id)) continue;
    if (view.class_names.empty()) view.class_names = t.class_names;
    view.tracks.push_back(track_view(t));
    view.hypotheses.push_back(hypothesis(t, view.tracks.back()));
  }
  return view;
}

std::uint8_t action_kind(Decision::Kind kind) {
  switch (kind) {
    case Decision::Kind::sort: return msg::SortingAction::SORT;
    case Decision::Kind::isolate: return msg::SortingAction::ISOLATE;
    case Decision::Kind::look: return msg::SortingAction::LOOK_AGAIN;
    case Decision::Kind::none: break;
  }
  return msg::SortingAction::NONE;
}

const char* action_verb(Decision::Kind kind) {
  switch (kind) {
    case Decision::Kind::sort: return "sort";
    case Decision::Kind::isolate: return "isolate";
    case Decision::Kind::look: return "look again at";
    case Decision::Kind::none: break;
  }
  return "leave";
}

msg::StageTiming timing(const char* stage, std::chrono::steady_clock::duration d) {
  msg::StageTiming t;
  t.stage = stage;
  t.milliseconds = std::chrono::duration<double, std::milli>(d).count();
  return t;
}

}  // namespace gpipm::sorting
