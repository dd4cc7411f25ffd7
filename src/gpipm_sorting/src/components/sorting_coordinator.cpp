// gpipm_sorting::SortingCoordinator: drives the sorting loop (SortingLoop, the one `gpipm sort evaluate` drives
// too) over DDS. Each cycle it asks the sensor for an observation (`trigger`), waits for the scene model's `state`
// of that view, hands its tracks to the loop, which chooses with the policy (parameter `policy`: gp_ipm, greedy,
// random; svm = gp_ipm fed by an SVM classifier), sends the action on `action` (target = the track's position;
// the executor picks the object there, or for LOOK_AGAIN the arm's camera looks at it from another side, at most
// `max_looks` times per object), waits for its `result`, and publishes a
// CycleReport on `report`. The loop ends it when the table is seen empty twice or at `max_cycles`; a wait that
// times out ends it too; the reason is logged, and with `exit_when_done` the process shuts down (the demo ends).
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
#include <set>

#include "coordinator_messages.hpp"
#include "coordinator_parameters.hpp"
#include "gpipm_learning/open_set.hpp"
#include "gpipm_sorting/input_pause.hpp"
#include "gpipm_sorting/operator_dialogue.hpp"
#include "gpipm_sorting/sorting_loop.hpp"

namespace gpipm::sorting {

namespace msg = gpipm_interfaces::msg;
using Clock = std::chrono::steady_clock;
using Seconds = std::chrono::duration<double>;

class SortingCoordinator : public gpipm::Node {
 public:
  explicit SortingCoordinator(const gpipm::NodeOptions& options)
      : Node("sorting_coordinator", options),
        p_(declare_coordinator_parameters(*this)),
        loop_(std::make_unique<SortingLoop>(make_loop_policy(), p_.loop)),
        pause_(p_.max_pause, p_.resume_grace) {
    create_topics();
    phase_started_ = Clock::now();
    // Follow: every state is a view to decide on, without triggers or waits; drive: the timer runs the cycles.
    if (!p_.follow) timer_ = create_wall_timer(std::chrono::milliseconds(20), [this] { tick(); });
    get_logger().info("policy %s, at most %d cycles%s", loop_->policy().name().c_str(), p_.loop.max_cycles,
                      p_.follow ? ", following the scene states (no triggers, no waiting)" : "");
  }

 private:
  enum class Phase { starting, observing, acting, done };

  void create_topics() {
    trigger_ = create_publisher<std_msgs::msg::String>("trigger", gpipm::QoS::reliable(10));
    action_ = create_publisher<msg::SortingAction>("action", gpipm::QoS::reliable(10));
    report_ = create_publisher<msg::CycleReport>("report", gpipm::QoS::reliable(50));
    state_sub_ = create_subscription<msg::SceneState>("state", gpipm::QoS::reliable(10),
                                                      [this](const msg::SceneState& s) { on_state(s); });
    result_sub_ = create_subscription<msg::ActionResult>("result", gpipm::QoS::reliable(10),
                                                         [this](const msg::ActionResult& r) { on_result(r); });
    required_ = p_.required;
    if (required_.empty()) required_ = {state_sub_->topic_name(), result_sub_->topic_name()};
    for (auto& t : required_) t = resolve_name(t);
    status_ = create_publisher<std_msgs::msg::String>("~/status", gpipm::QoS::latched(1));
    round_pub_ = create_publisher<std_msgs::msg::String>("round", gpipm::QoS::reliable(10));
  }

  std::unique_ptr<Policy> make_loop_policy() const {
    return make_policy(p_.policy, p_.policy_options);
  }

  // --- the cycle's waits (drive) ---

  Phase phase() const {
    if (done_) return Phase::done;
    switch (loop_->state()) {
      case SortingLoop::State::observing: return Phase::observing;
      case SortingLoop::State::acting: return Phase::acting;
      case SortingLoop::State::finished: return Phase::done;
      case SortingLoop::State::idle: break;
    }
    return Phase::starting;  // before the first cycle, or between rounds
  }

  int cycle() const { return p_.follow ? followed_ : loop_->cycle(); }

  void tick() {
    if (phase() == Phase::done || !inputs_present()) return;
    const auto waited = Clock::now() - phase_started_;
    switch (phase()) {
      case Phase::starting:
        if (waited >= start_delay_) handle(loop_->cycle() == 0 ? loop_->start() : loop_->begin_round());
        break;
      case Phase::observing:
        await_observation(waited);
        break;
      case Phase::acting:
        if (waited > p_.action_timeout)
          finish("no result for action " + std::to_string(action_id_) + " within " + seconds(p_.action_timeout) +
                 " s on " + result_sub_->topic_name() + ": is the executor running?");
        break;
      case Phase::done:
        break;
    }
  }

  void await_observation(Clock::duration waited) {
    // A best-effort camera may lose a 5 MB frame: ask again a few times before concluding the chain is down.
    if (waited > p_.retrigger_after && retries_ < p_.max_retries && waited <= p_.observation_timeout) {
      ++retries_;
      get_logger().warn("cycle %d: no scene state %.1f s after the trigger (a lost view?): triggering again (%d of %d)",
                        cycle(), p_.retrigger_after.count(), retries_, p_.max_retries);
      return send_trigger();
    }
    if (Clock::now() - cycle_started_ > p_.observation_timeout)
      finish("no scene state within " + seconds(p_.observation_timeout) + " s of cycle " + std::to_string(cycle()) +
             "'s trigger on " + trigger_->topic_name() + ": is the sensor, perception or scene model running?");
  }

  // --- pause and resume while a required publisher is missing ---

  // Checks the required publishers every 250 ms; pauses on a loss and resumes on the return.
  bool inputs_present() {
    const auto now_steady = Clock::now();
    if (now_steady - last_presence_check_ < std::chrono::milliseconds(250)) return !pause_.paused();
    last_presence_check_ = now_steady;
    const bool starting = phase() == Phase::starting;
    switch (pause_.update(missing_publishers(), now_steady, starting)) {
      case InputPause::Event::paused:
        set_status(starting ? "waiting: no publisher of " + pause_.missing() + " yet"
                            : "paused in cycle " + std::to_string(cycle()) + ": no publisher of " + pause_.missing() +
                                  " (its process or host is gone)");
        break;
      case InputPause::Event::gave_up:
        finish("no publisher of " + pause_.missing() + " for " + seconds(p_.max_pause) + " s" +
               (starting ? ": is it running, under that name?" : ""));
        break;
      case InputPause::Event::back:
        // A recorder on another host may not see them yet: DDS volatile samples written before its reader
        // matches them never reach it, so the cycle waits before anything new is published.
        if (p_.resume_grace.count() > 0)
          get_logger().info("cycle %d: every required publisher is back; resuming in %.1f s, once the other hosts "
                            "have found them too", cycle(), p_.resume_grace.count());
        break;
      case InputPause::Event::resumed:
        resume(pause_.pause_length());
        break;
      case InputPause::Event::none:
        break;
    }
    return !pause_.paused();
  }

  std::string missing_publishers() {
    if (!graph_) graph_ = std::make_unique<gpipm::GraphView>(context());
    std::set<std::string> published;
    for (const auto& e : graph_->endpoints())
      if (e.is_publication && !e.name.empty()) published.insert(e.name);
    std::string missing;
    for (const auto& t : required_)
      if (published.count(t) == 0) missing += (missing.empty() ? "" : ", ") + t;
    return missing;
  }

  void resume(Clock::duration pause) {
    // The pause does not count against the cycle's timeouts.
    phase_started_ += pause;
    cycle_started_ += pause;
    if (phase() == Phase::starting) return set_status("running: every required publisher is there");
    char after[32];
    std::snprintf(after, sizeof after, "%.1f", Seconds(pause).count());
    set_status("resumed in cycle " + std::to_string(cycle()) + " after " + after +
               " s: every required publisher is back");
    // What was in flight may have been lost with the peer: ask again.
    if (phase() == Phase::observing) send_trigger();
    if (phase() == Phase::acting) action_->publish(msg::SortingAction(report_msg_.action));
  }

  void set_status(const std::string& text) {
    if (text.rfind("paused", 0) == 0 || text.rfind("waiting", 0) == 0) get_logger().warn("%s", text.c_str());
    else get_logger().info("%s", text.c_str());
    std_msgs::msg::String m;
    m.data = text;
    status_->publish(std::move(m));
  }

  static std::string seconds(Seconds d) { return std::to_string(static_cast<int>(d.count())); }

  // --- what the loop asks for ---

  void handle(const LoopStep& step) {
    switch (step.kind) {
      case LoopStep::Kind::observe: return begin_cycle();
      case LoopStep::Kind::act: return send_action(step.decision);
      case LoopStep::Kind::next_round: return announce_round(step.reason);
      case LoopStep::Kind::finish: return finish(step.reason);
    }
  }

  void begin_cycle() {
    retries_ = 0;
    cycle_started_ = Clock::now();
    send_trigger();
  }

  void send_trigger() {
    phase_started_ = Clock::now();
    trigger_time_ = now();
    std_msgs::msg::String t;
    t.data = "cycle " + std::to_string(cycle());
    trigger_->publish(std::move(t));
  }

  // --- a scene state: the view the loop (drive) or the policy alone (follow) decides on ---

  void on_state(const msg::SceneState& s) {
    if (done_) return;
    if (!p_.follow && phase() != Phase::observing) return;
    if (p_.follow) {
      ++followed_;
      phase_started_ = Clock::now();  // no trigger to time from: the observation stage is this state's handling
    } else if (gpipm::Time::from_sec_nanosec(s.header.stamp.sec, s.header.stamp.nanosec) < trigger_time_) {
      return;  // a view from before this cycle's trigger
    }
    observed_ = Clock::now();
    TableView view = table_view(s);
    if (!open_set_checked_ && !class_names_.empty()) adopt_open_set();
    for (uint32_t id : s.unexpected_changes) get_logger().warn("cycle %d: track %u changed without an action", cycle(), id);
    start_report(s, view);
    if (!p_.follow) return handle(loop_->on_view(std::move(view.tracks), classes()));
    last_decision_ = loop_->decide(std::move(view.tracks), classes());
    if (last_decision_.kind != Decision::Kind::none) send_action(last_decision_);
  }

  int classes() const { return static_cast<int>(class_names_.size()); }

  TableView table_view(const msg::SceneState& s) {
    TableView view = gpipm::sorting::table_view(s, [this](uint32_t id) { return loop_->refused(id); });
    view_header_ = s.header;
    positions_ = std::move(view.positions);
    if (class_names_.empty()) class_names_ = std::move(view.class_names);
    return view;
  }

  void start_report(const msg::SceneState& s, TableView& view) {
    report_msg_ = msg::CycleReport{};
    report_msg_.header = s.header;
    report_msg_.cycle = static_cast<uint32_t>(cycle());
    report_msg_.object_count = static_cast<uint32_t>(view.tracks.size());
    report_msg_.policy = loop_->policy().name();
    report_msg_.hypotheses = std::move(view.hypotheses);
    report_msg_.timings = {timing("observation", observed_ - phase_started_)};
  }

  // --- the action and its result ---

  msg::SortingAction make_action(const Decision& d) {
    msg::SortingAction a;
    a.header = view_header_;
    a.action_id = ++action_id_;
    a.cycle = static_cast<uint32_t>(cycle());
    a.kind = action_kind(d.kind);
    a.track_id = d.track_id;
    if (d.kind == Decision::Kind::sort) a.bin = class_names_.at(static_cast<std::size_t>(d.bin));
    a.target = positions_.at(d.track_id);  // sort, isolate: the object there; look: the camera looks at it
    return a;
  }

  void send_action(const Decision& d) {
    msg::SortingAction a = make_action(d);
    get_logger().info("cycle %d: %u objects; %s track %u%s (%s)", cycle(), report_msg_.object_count, action_verb(d.kind),
                      d.track_id, d.kind == Decision::Kind::sort ? (" into " + a.bin).c_str() : "", d.reason.c_str());
    report_msg_.timings.push_back(timing("decide", Clock::now() - observed_));
    report_msg_.action = a;
    phase_started_ = Clock::now();
    action_->publish(std::move(a));
    if (p_.follow) report_->publish(report_msg_);
  }

  void on_result(const msg::ActionResult& r) {
    // Refused without the operator naming the object: a phantom of the segmentation, offered less.
    const ActionOutcome outcome{r.success, !r.success && !parse_correction(r.message).empty()};
    if (p_.follow) {
      // The recorded session's results, counted as they were live: on the track this replay decided on too.
      const bool ours = last_decision_.kind != Decision::Kind::none && last_decision_.track_id == r.track_id;
      return loop_->record(r.track_id, ours ? last_decision_.kind : Decision::Kind::none, outcome);
    }
    if (phase() != Phase::acting || r.action_id != action_id_) return;
    report_msg_.result = r;
    report_msg_.timings.push_back(timing("act", Clock::now() - phase_started_));
    if (r.success) get_logger().info("cycle %d: %s", cycle(), r.message.c_str());
    else get_logger().warn("cycle %d: action refused: %s", cycle(), r.message.c_str());
    report_->publish(report_msg_);
    handle(loop_->on_result(outcome));
  }

  // The classes are known from the first scene state: an "unknown" among them is the open set's set-aside bin.
  void adopt_open_set() {
    open_set_checked_ = true;
    const auto it = std::find(class_names_.begin(), class_names_.end(), gpipm::learning::kUnknownClass);
    if (it == class_names_.end()) return;
    p_.policy_options.unknown_bin = static_cast<int>(it - class_names_.begin());
    loop_->replace_policy(make_loop_policy());
    get_logger().info("open set: objects most likely '%s' are set aside into that bin", gpipm::learning::kUnknownClass);
  }

  // A new table (the simulator lays it, the scene model starts empty); its first view after round_delay.
  void announce_round(const std::string& why) {
    std_msgs::msg::String m;
    m.data = "round " + std::to_string(loop_->round() + 1);
    round_pub_->publish(std::move(m));
    get_logger().info("round %d of %d: a new table after %d cycles (%s), %d objects sorted so far", loop_->round() + 1,
                      p_.loop.rounds, cycle(), why.c_str(), loop_->sorted());
    start_delay_ = p_.round_delay;
    phase_started_ = Clock::now();
  }

  void finish(const std::string& reason) {
    if (done_) return;
    done_ = true;
    const std::string rounds = p_.loop.rounds > 1 ? " in " + std::to_string(loop_->round()) + " rounds" : "";
    get_logger().info("sorting finished: %s; %d cycles%s, %d objects sorted", reason.c_str(), cycle(), rounds.c_str(),
                      loop_->sorted());
    if (p_.exit_when_done) context()->shutdown("sorting finished: " + reason);
  }

  CoordinatorParameters p_;
  std::unique_ptr<SortingLoop> loop_;
  InputPause pause_;
  bool open_set_checked_ = false, done_ = false;
  Seconds start_delay_ = p_.start_delay;  // then round_delay before each new round's first view
  int retries_ = 0, followed_ = 0;
  Clock::time_point cycle_started_, phase_started_, observed_, last_presence_check_;
  gpipm::Time trigger_time_;
  uint64_t action_id_ = 0;
  std::vector<std::string> class_names_;
  std_msgs::msg::Header view_header_;                        // of the scene state the last decision was made on
  std::map<uint32_t, geometry_msgs::msg::Point> positions_;  // its tracks' positions
  Decision last_decision_;                                   // follow: what this replay decided last
  msg::CycleReport report_msg_;
  std::vector<std::string> required_;
  std::unique_ptr<gpipm::GraphView> graph_;
  std::shared_ptr<gpipm::Publisher<std_msgs::msg::String>> trigger_, status_, round_pub_;
  std::shared_ptr<gpipm::Publisher<msg::SortingAction>> action_;
  std::shared_ptr<gpipm::Publisher<msg::CycleReport>> report_;
  std::shared_ptr<gpipm::Subscription<msg::SceneState>> state_sub_;
  std::shared_ptr<gpipm::Subscription<msg::ActionResult>> result_sub_;
  std::shared_ptr<gpipm::Timer> timer_;
};

}  // namespace gpipm::sorting

GPIPM_REGISTER_COMPONENT_AS(gpipm_sorting, SortingCoordinator, gpipm::sorting::SortingCoordinator)
