// gpipm_sorting::SortingCoordinator: runs the perception-action cycles over DDS. Each cycle it asks the sensor
// for an observation (`trigger`), waits for the scene model's `state` of that view, chooses an action with the
// policy (parameter `policy`: gp_ipm, greedy, random; svm = gp_ipm fed by an SVM classifier), sends it on
// `action` (target = the track's position; the executor picks the object there), waits for its `result`, and
// publishes a CycleReport on `report`. It stops when the table is seen empty twice, at `max_cycles`, or when a
// wait times out; the reason is logged, and with `exit_when_done` the process shuts down (the demo ends).
// With `mode: follow` it only decides: on every scene state (of a replayed session) it publishes the action it
// would take, so a replay shows whether perception, classification and the scene model reproduce the decisions.
// While a required input has no publisher on the network (`required_publishers`; its process died or its host
// is unreachable, which DDS declares when the participant's lease runs out), the cycle pauses with the reason on
// `~/status` and in the log; when it is back (for `resume_grace`, so that other hosts find it too) the cycle
// resumes where it was: the view is requested again, or the pending action sent again under its id (an executor
// answers a repeat with the result it already gave).
// When the classifier has an open set (its class names end in "unknown", ObjectClassifier's unknown_* parameters),
// the policy sets an object most likely unknown aside into the "unknown" bin instead of a known category's.
// With `rounds` > 1 an empty table starts the next round instead of ending: "round N" on `round` (the simulator
// lays a new table, the scene model starts empty), and cycles go on; a soak run is many rounds.
#include <gpipm/component.hpp>
#include <gpipm/graph.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/cycle_report.hpp>
#include <gpipm_interfaces/msg/scene_state.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <std_msgs/msg/string.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "gpipm_learning/open_set.hpp"
#include "gpipm_sorting/operator_dialogue.hpp"
#include "gpipm_sorting/policy.hpp"

namespace gpipm::sorting {

namespace msg = gpipm_interfaces::msg;
using Clock = std::chrono::steady_clock;

class SortingCoordinator : public gpipm::Node {
 public:
  explicit SortingCoordinator(const gpipm::NodeOptions& options) : Node("sorting_coordinator", options) {
    const auto policy = declare_parameter<std::string>("policy", "gp_ipm", "gp_ipm, svm, greedy or random");
    PolicyOptions po;
    po.confidence_threshold = declare_parameter<double>("confidence_threshold", po.confidence_threshold,
                                                        "sort only above this confidence (gp_ipm, svm)");
    po.max_investigations = static_cast<int>(declare_parameter<int64_t>(
        "max_investigations", po.max_investigations, "isolate an object at most this often"));
    po.seed = static_cast<uint64_t>(declare_parameter<int64_t>("seed", 1, "seed of the random policy"));
    policy_ = make_policy(policy, po);
    policy_name_ = policy;
    policy_options_ = po;
    max_cycles_ = static_cast<int>(declare_parameter<int64_t>("max_cycles", 40, "stop after this many cycles of a round"));
    rounds_ = static_cast<int>(declare_parameter<int64_t>("rounds", 1, "tables to sort, one after the other"));
    if (rounds_ < 1) throw std::invalid_argument("parameter rounds must be at least 1");
    round_delay_ = std::chrono::duration<double>(declare_parameter<double>(
        "round_delay", 0.5, "seconds between announcing a new round and its first view"));
    observation_timeout_ = std::chrono::duration<double>(
        declare_parameter<double>("observation_timeout", 20.0, "seconds to wait for the scene state of a view"));
    action_timeout_ = std::chrono::duration<double>(
        declare_parameter<double>("action_timeout", 20.0, "seconds to wait for an action's result"));
    retrigger_after_ = std::chrono::duration<double>(declare_parameter<double>(
        "retrigger_after", 4.0, "seconds without a scene state before the view is requested again"));
    max_retries_ = static_cast<int>(declare_parameter<int64_t>("max_retries", 3, "view requests per cycle beyond the first"));
    start_delay_ = std::chrono::duration<double>(
        declare_parameter<double>("start_delay", 2.0, "seconds before the first cycle (discovery settles)"));
    exit_when_done_ = declare_parameter<bool>("exit_when_done", false, "shut the process down when finished");
    const auto mode = declare_parameter<std::string>(
        "mode", "drive", "drive: run the cycles; follow: decide on every scene state without triggering or "
                         "waiting (replaying a recorded session)");
    if (mode != "drive" && mode != "follow")
      throw std::invalid_argument("parameter mode must be drive or follow, got '" + mode + "'");
    follow_ = mode == "follow";
    required_ = declare_parameter<std::vector<std::string>>(
        "required_publishers", {},
        "topics that must have a publisher somewhere on the network, else the cycle pauses (empty: state and result)");
    max_pause_ = std::chrono::duration<double>(declare_parameter<double>(
        "max_pause", 120.0, "seconds to wait for a missing required publisher before the session ends"));
    resume_grace_ = std::chrono::duration<double>(declare_parameter<double>(
        "resume_grace", 1.5,
        "seconds the required publishers must be back before a paused cycle resumes (the other hosts, such as a "
        "recorder's, find a rejoined host at its next discovery announcement, up to one SPDP interval later)"));
    trigger_ = create_publisher<std_msgs::msg::String>("trigger", gpipm::QoS::reliable(10));
    action_ = create_publisher<msg::SortingAction>("action", gpipm::QoS::reliable(10));
    report_ = create_publisher<msg::CycleReport>("report", gpipm::QoS::reliable(50));
    state_sub_ = create_subscription<msg::SceneState>("state", gpipm::QoS::reliable(10),
                                                      [this](const msg::SceneState& s) { on_state(s); });
    result_sub_ = create_subscription<msg::ActionResult>("result", gpipm::QoS::reliable(10),
                                                         [this](const msg::ActionResult& r) { on_result(r); });
    if (required_.empty()) required_ = {state_sub_->topic_name(), result_sub_->topic_name()};
    for (auto& t : required_) t = resolve_name(t);
    status_ = create_publisher<std_msgs::msg::String>("~/status", gpipm::QoS::latched(1));
    round_pub_ = create_publisher<std_msgs::msg::String>("round", gpipm::QoS::reliable(10));
    phase_started_ = Clock::now();
    if (follow_) {
      phase_ = Phase::observing;  // every state is a view to decide on; results only count refusals
    } else {
      timer_ = create_wall_timer(std::chrono::milliseconds(20), [this] { tick(); });
    }
    get_logger().info("policy %s, at most %d cycles%s", policy_->name().c_str(), max_cycles_,
                      follow_ ? ", following the scene states (no triggers, no waiting)" : "");
  }

 private:
  enum class Phase { starting, observing, acting, done };

  void tick() {
    if (phase_ == Phase::done || !inputs_present()) return;
    const auto waited = Clock::now() - phase_started_;
    switch (phase_) {
      case Phase::starting:
        if (waited >= start_delay_) observe();
        break;
      case Phase::observing:
        // A best-effort camera may lose a 5 MB frame: ask again a few times before concluding the chain is down.
        if (waited > retrigger_after_ && retries_ < max_retries_ && waited <= observation_timeout_) {
          ++retries_;
          get_logger().warn("cycle %d: no scene state %.1f s after the trigger (a lost view?): triggering again (%d of %d)",
                            cycle_, retrigger_after_.count(), retries_, max_retries_);
          send_trigger();
          break;
        }
        if (Clock::now() - cycle_started_ > observation_timeout_)
          finish("no scene state within " + seconds(observation_timeout_) + " s of cycle " + std::to_string(cycle_) +
                 "'s trigger on " + trigger_->topic_name() + ": is the sensor, perception or scene model running?");
        break;
      case Phase::acting:
        if (waited > action_timeout_)
          finish("no result for action " + std::to_string(action_id_) + " within " + seconds(action_timeout_) +
                 " s on " + result_sub_->topic_name() + ": is the executor running?");
        break;
      case Phase::done:
        break;
    }
  }

  // Checks the required publishers every 250 ms; pauses on a loss and resumes on the return.
  bool inputs_present() {
    const auto now_steady = Clock::now();
    if (now_steady - last_presence_check_ < std::chrono::milliseconds(250)) return !paused_;
    last_presence_check_ = now_steady;
    if (!graph_) graph_ = std::make_unique<gpipm::GraphView>(context());
    std::set<std::string> published;
    for (const auto& e : graph_->endpoints())
      if (e.is_publication && !e.name.empty()) published.insert(e.name);
    std::string missing;
    for (const auto& t : required_)
      if (published.count(t) == 0) missing += (missing.empty() ? "" : ", ") + t;
    if (!missing.empty()) back_since_.reset();
    if (!missing.empty() && (!paused_ || missing != missing_)) {
      // Peers of one host are declared lost one by one, as each lease runs out: say so when the list changes.
      if (!paused_) paused_since_ = now_steady;
      paused_ = true;
      missing_ = missing;
      set_status(phase_ == Phase::starting ? "waiting: no publisher of " + missing + " yet"
                                           : "paused in cycle " + std::to_string(cycle_) + ": no publisher of " +
                                                 missing + " (its process or host is gone)");
    } else if (!missing.empty() && paused_ && now_steady - paused_since_ > max_pause_) {
      finish("no publisher of " + missing_ + " for " + seconds(max_pause_) + " s" +
             (phase_ == Phase::starting ? ": is it running, under that name?" : ""));
      return false;
    } else if (missing.empty() && paused_ && phase_ != Phase::starting && !back_since_) {
      // We see the publishers again, but a recorder on another host may not yet: DDS volatile samples written
      // before its reader matches them never reach it, so the cycle waits before anything new is published.
      back_since_ = now_steady;
      if (resume_grace_.count() > 0)
        get_logger().info("cycle %d: every required publisher is back; resuming in %.1f s, once the other hosts "
                          "have found them too", cycle_, resume_grace_.count());
    } else if (missing.empty() && paused_ && (phase_ == Phase::starting || now_steady - *back_since_ >= resume_grace_)) {
      paused_ = false;
      back_since_.reset();
      const auto pause = now_steady - paused_since_;
      // The pause does not count against the cycle's timeouts.
      phase_started_ += std::chrono::duration_cast<Clock::duration>(pause);
      cycle_started_ += std::chrono::duration_cast<Clock::duration>(pause);
      if (phase_ == Phase::starting) {
        set_status("running: every required publisher is there");
      } else {
        char after[32];
        std::snprintf(after, sizeof after, "%.1f", std::chrono::duration<double>(pause).count());
        set_status("resumed in cycle " + std::to_string(cycle_) + " after " + after +
                   " s: every required publisher is back");
        // What was in flight may have been lost with the peer: ask again.
        if (phase_ == Phase::observing) send_trigger();
        if (phase_ == Phase::acting) action_->publish(msg::SortingAction(report_msg_.action));
      }
    }
    return !paused_;
  }

  void set_status(const std::string& text) {
    if (text.rfind("paused", 0) == 0 || text.rfind("waiting", 0) == 0) get_logger().warn("%s", text.c_str());
    else get_logger().info("%s", text.c_str());
    std_msgs::msg::String m;
    m.data = text;
    status_->publish(std::move(m));
  }

  static std::string seconds(std::chrono::duration<double> d) { return std::to_string(static_cast<int>(d.count())); }

  void observe() {
    if (cycle_ - round_first_cycle_ >= max_cycles_)
      return finish("cycle limit " + std::to_string(max_cycles_) + " reached");
    ++cycle_;
    phase_ = Phase::observing;
    retries_ = 0;
    cycle_started_ = Clock::now();
    send_trigger();
  }

  void send_trigger() {
    phase_started_ = Clock::now();
    trigger_time_ = now();
    std_msgs::msg::String t;
    t.data = "cycle " + std::to_string(cycle_);
    trigger_->publish(std::move(t));
  }

  // What the policy is offered of a scene state: the tracks on the table (not refused twice), what the report
  // keeps of each, and every track by id.
  struct TableView {
    std::vector<TrackView> tracks;
    std::vector<msg::ClassHypothesis> hypotheses;
    std::map<uint32_t, const msg::ObjectTrack*> by_id;
  };

  void on_state(const msg::SceneState& s) {
    if (phase_ != Phase::observing) return;
    const gpipm::Time stamp = gpipm::Time::from_sec_nanosec(s.header.stamp.sec, s.header.stamp.nanosec);
    if (follow_) {
      ++cycle_;
      phase_started_ = Clock::now();  // no trigger to time from: the observation stage is this state's handling
    } else if (stamp < trigger_time_) {
      return;  // a view from before this cycle's trigger
    }
    const auto observed = Clock::now();
    TableView view = table_view(s);
    if (!open_set_checked_ && !class_names_.empty()) adopt_open_set();
    for (uint32_t id : s.unexpected_changes)
      get_logger().warn("cycle %d: track %u changed without an action", cycle_, id);
    const Decision d = policy_->choose(view.tracks, static_cast<int>(class_names_.size()));
    start_report(s, view, observed);
    if (d.kind == Decision::Kind::none) return on_empty_view();
    empty_views_ = 0;
    send_action(make_action(s, d, *view.by_id.at(d.track_id)), d, view.tracks.size(), observed);
  }

  TableView table_view(const msg::SceneState& s) {
    TableView view;
    for (const auto& t : s.tracks) {
      view.by_id[t.track_id] = &t;
      const bool on_table = t.status == msg::ObjectTrack::STATUS_PRESENT ||
                            t.status == msg::ObjectTrack::STATUS_INVESTIGATING ||
                            t.status == msg::ObjectTrack::STATUS_MOVED;
      if (!on_table || t.belief.empty() || refusals_[t.track_id] >= 2) continue;
      TrackView v;
      v.track_id = t.track_id;
      v.position = {t.position.x, t.position.y, t.position.z};
      v.belief = Eigen::Map<const Eigen::VectorXd>(t.belief.data(), static_cast<Eigen::Index>(t.belief.size()));
      v.investigations = investigations_[t.track_id];
      if (class_names_.empty()) class_names_ = t.class_names;
      msg::ClassHypothesis h;  // the report keeps what the policy saw of each object
      h.object_id = t.track_id;
      h.class_names = t.class_names;
      h.probabilities = t.belief;
      h.confidence = v.confidence();
      if (v.label() >= 0 && static_cast<std::size_t>(v.label()) < t.class_names.size())
        h.label = t.class_names[static_cast<std::size_t>(v.label())];
      view.hypotheses.push_back(std::move(h));
      view.tracks.push_back(std::move(v));
    }
    return view;
  }

  void start_report(const msg::SceneState& s, TableView& view, Clock::time_point observed) {
    report_msg_ = msg::CycleReport{};
    report_msg_.header = s.header;
    report_msg_.cycle = static_cast<uint32_t>(cycle_);
    report_msg_.object_count = static_cast<uint32_t>(view.tracks.size());
    report_msg_.policy = policy_->name();
    report_msg_.hypotheses = std::move(view.hypotheses);
    msg::StageTiming wait;
    wait.stage = "observation";
    wait.milliseconds = std::chrono::duration<double, std::milli>(observed - phase_started_).count();
    report_msg_.timings = {wait};
  }

  // Nothing to act on: look once more before concluding that the table (or this round) is done.
  void on_empty_view() {
    if (follow_) return;
    if (++empty_views_ >= 2) {
      if (round_ < rounds_) return next_round();
      return finish("the table is empty after " + std::to_string(cycle_) + " cycles" +
                    (rounds_ > 1 ? " (" + std::to_string(rounds_) + " rounds)" : ""));
    }
    observe();
  }

  msg::SortingAction make_action(const msg::SceneState& s, const Decision& d, const msg::ObjectTrack& track) {
    msg::SortingAction a;
    a.header = s.header;
    a.action_id = ++action_id_;
    a.cycle = static_cast<uint32_t>(cycle_);
    a.kind = d.kind == Decision::Kind::sort ? msg::SortingAction::SORT : msg::SortingAction::ISOLATE;
    a.track_id = d.track_id;
    if (d.kind == Decision::Kind::sort) a.bin = class_names_.at(static_cast<std::size_t>(d.bin));
    a.target.x = track.position.x;
    a.target.y = track.position.y;
    a.target.z = track.position.z;
    return a;
  }

  void send_action(msg::SortingAction a, const Decision& d, std::size_t objects, Clock::time_point observed) {
    if (d.kind == Decision::Kind::isolate) ++investigations_[d.track_id];
    get_logger().info("cycle %d: %zu objects; %s track %u%s (%s)", cycle_, objects,
                      d.kind == Decision::Kind::sort ? "sort" : "isolate", d.track_id,
                      d.kind == Decision::Kind::sort ? (" into " + a.bin).c_str() : "", d.reason.c_str());
    msg::StageTiming decide;
    decide.stage = "decide";
    decide.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - observed).count();
    report_msg_.timings.push_back(decide);
    report_msg_.action = a;
    if (follow_) {
      action_->publish(std::move(a));
      report_->publish(report_msg_);
      return;
    }
    phase_ = Phase::acting;
    phase_started_ = Clock::now();
    action_->publish(std::move(a));
  }

  void on_result(const msg::ActionResult& r) {
    if (follow_) {
      // The recorded session's results: a refused track is offered less, exactly as it was live.
      if (!r.success && gpipm::sorting::parse_correction(r.message).empty()) ++refusals_[r.track_id];
      return;
    }
    if (phase_ != Phase::acting || r.action_id != action_id_) return;
    report_msg_.result = r;
    msg::StageTiming act;
    act.stage = "act";
    act.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - phase_started_).count();
    report_msg_.timings.push_back(act);
    if (!r.success) {
      // Twice refused: a phantom of the segmentation, not offered again; unless the operator said what it is.
      if (gpipm::sorting::parse_correction(r.message).empty()) ++refusals_[r.track_id];
      get_logger().warn("cycle %d: action refused: %s", cycle_, r.message.c_str());
    } else {
      get_logger().info("cycle %d: %s", cycle_, r.message.c_str());
      if (report_msg_.action.kind == msg::SortingAction::SORT) ++sorted_;
    }
    report_->publish(report_msg_);
    observe();
  }

  // The classes are known from the first scene state: an "unknown" among them is the open set's set-aside bin.
  void adopt_open_set() {
    open_set_checked_ = true;
    const auto it = std::find(class_names_.begin(), class_names_.end(), gpipm::learning::kUnknownClass);
    if (it == class_names_.end()) return;
    policy_options_.unknown_bin = static_cast<int>(it - class_names_.begin());
    policy_ = make_policy(policy_name_, policy_options_);
    get_logger().info("open set: objects most likely '%s' are set aside into that bin", gpipm::learning::kUnknownClass);
  }

  // A new table: what was learnt about this one's tracks does not carry over (the scene model's ids start again).
  void next_round() {
    ++round_;
    round_first_cycle_ = cycle_;
    empty_views_ = 0;
    investigations_.clear();
    refusals_.clear();
    std_msgs::msg::String m;
    m.data = "round " + std::to_string(round_);
    round_pub_->publish(std::move(m));
    get_logger().info("round %d of %d: a new table after %d cycles, %d objects sorted so far", round_, rounds_,
                      cycle_, sorted_);
    phase_ = Phase::starting;
    start_delay_ = round_delay_;
    phase_started_ = Clock::now();
  }

  void finish(const std::string& reason) {
    if (phase_ == Phase::done) return;
    phase_ = Phase::done;
    get_logger().info("sorting finished: %s; %d cycles, %d objects sorted", reason.c_str(), cycle_, sorted_);
    if (exit_when_done_) context()->shutdown("sorting finished: " + reason);
  }

  std::unique_ptr<Policy> policy_;
  std::string policy_name_;
  PolicyOptions policy_options_;
  bool open_set_checked_ = false;
  int max_cycles_ = 40, rounds_ = 1, round_ = 1, round_first_cycle_ = 0;
  std::chrono::duration<double> observation_timeout_{20}, action_timeout_{20}, start_delay_{2}, retrigger_after_{4},
      max_pause_{120}, round_delay_{0.5}, resume_grace_{1.5};
  int max_retries_ = 3, retries_ = 0;
  Clock::time_point cycle_started_;
  bool exit_when_done_ = false, follow_ = false;
  Phase phase_ = Phase::starting;
  Clock::time_point phase_started_;
  gpipm::Time trigger_time_;
  int cycle_ = 0, empty_views_ = 0, sorted_ = 0;
  uint64_t action_id_ = 0;
  std::vector<std::string> class_names_;
  std::map<uint32_t, int> investigations_, refusals_;
  msg::CycleReport report_msg_;
  std::shared_ptr<gpipm::Publisher<std_msgs::msg::String>> trigger_;
  std::shared_ptr<gpipm::Publisher<msg::SortingAction>> action_;
  std::shared_ptr<gpipm::Publisher<msg::CycleReport>> report_;
  std::shared_ptr<gpipm::Subscription<msg::SceneState>> state_sub_;
  std::shared_ptr<gpipm::Subscription<msg::ActionResult>> result_sub_;
  std::shared_ptr<gpipm::Publisher<std_msgs::msg::String>> status_;
  std::shared_ptr<gpipm::Publisher<std_msgs::msg::String>> round_pub_;
  std::shared_ptr<gpipm::Timer> timer_;
  std::vector<std::string> required_;
  std::unique_ptr<gpipm::GraphView> graph_;
  bool paused_ = false;
  std::string missing_;  // the required publishers missing when last reported
  Clock::time_point paused_since_, last_presence_check_;
  std::optional<Clock::time_point> back_since_;  // when the missing publishers were all seen again
};

}  // namespace gpipm::sorting

GPIPM_REGISTER_COMPONENT_AS(gpipm_sorting, SortingCoordinator, gpipm::sorting::SortingCoordinator)
