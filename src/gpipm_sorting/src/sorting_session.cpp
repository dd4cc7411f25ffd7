#include "gpipm_sorting/sorting_session.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <utility>

#include "gpipm_learning/open_set.hpp"
#include "gpipm_scene/scene_model.hpp"
#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/pcl_cloud.hpp"
#include "gpipm_sim/rgbd_camera.hpp"
#include "gpipm_sim/sim_operator.hpp"
#include "gpipm_sim/viewpoints.hpp"
#include "gpipm_sorting/scene_observation.hpp"
#include "gpipm_sorting/session_learning.hpp"
#include "gpipm_sorting/sorting_loop.hpp"
#include "gpipm_sorting/track_evidence.hpp"

namespace gpipm::sorting {

using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// What one look at the table gave: the cloud, what was recognised in it and which track each recognised object is.
struct CycleView {
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  Recognition recognition;
  std::vector<int> track_of;
  std::vector<std::int32_t> object_id;  // ground truth per pixel (the evaluation's, never the policy's)
};

// How many world objects the track's segment of this view covers (ground truth; each with at least 10 % of the
// segment's points): 1 for a whole object alone, 2 or more for a merged segment, 0 when the view has no segment of
// it.
int objects_in_segment(const CycleView& view, int track_id) {
  for (std::size_t k = 0; k < view.recognition.objects.size() && k < view.track_of.size(); ++k) {
    if (view.track_of[k] != track_id) continue;
    std::map<std::int32_t, int> count;
    const pcl::Indices& indices = view.recognition.objects[k].indices;
    for (const auto i : indices)
      if (static_cast<std::size_t>(i) < view.object_id.size() && view.object_id[static_cast<std::size_t>(i)] > 0)
        count[view.object_id[static_cast<std::size_t>(i)]]++;
    int objects = 0;
    for (const auto& [id, n] : count) objects += 10 * n >= static_cast<int>(indices.size()) ? 1 : 0;
    return objects;
  }
  return 0;
}

// One session as its stages: disturb, look (render, recognise, integrate), judge the scene model's reports, offer
// the tracks to the policy, act (sort or isolate) through the simulated operator. Each cycle runs them in order.
class Session {
 public:
  Session(sim::World world, const Recogniser& recogniser, std::unique_ptr<Policy> policy,
          const std::vector<std::string>& classes, const SessionOptions& options)
      : world_(std::move(world)), classes_(classes), options_(options),
        loop_(std::move(policy), loop_options(options)),
        camera_(make_camera(world_, options)), model_(scene_parameters(options, classes)),
        // The arm (and the stranger) put objects only where the camera sees them: out of sight they could never
        // be sorted.
        arm_(options.seed, in_view(camera_, true)), stranger_(options.seed + 1, in_view(camera_, false)),  // stranger: the unannounced moves
        disturb_rng_(options.seed ^ 0x5eedULL),
        learning_(recogniser, classes, options.operator_corrects, options.scene.probability_floor),
        home_(camera_.pose()) {
    sim::prepare(world_);  // the meshes the camera renders and the operator places
    result_.policy = loop_.policy().name();
    result_.world = world_.name;
    result_.objects = world_.objects.size();
  }

  // The loop says what to do next; a cycle is one observation and what it led to.
  SessionResult run() && {
    for (LoopStep step = loop_.start(); step.kind == LoopStep::Kind::observe;) step = run_cycle(step.cycle);
    result_.left = world_.objects.size();
    result_.corrections = learning_.corrections();
    result_.views_learnt = learning_.views_learnt();
    return std::move(result_);
  }

 private:
  static sim::RgbdCamera make_camera(const sim::World& world, const SessionOptions& options) {
    sim::DepthNoiseOptions noise;
    noise.enabled = options.noise;
    return sim::RgbdCamera(sim::CameraIntrinsics{},
                           sim::default_camera_pose(world.table, options.camera_distance, options.camera_elevation,
                                                    options.camera_azimuth),
                           noise, options.seed);
  }
  static LoopOptions loop_options(const SessionOptions& options) {
    LoopOptions o;
    o.max_cycles = options.max_cycles;
    return o;
  }
  static scene::SceneParameters scene_parameters(const SessionOptions& options, const std::vector<std::string>& classes) {
    scene::SceneParameters p = options.scene;
    p.class_count = static_cast<int>(classes.size());
    return p;
  }
  // The arm sets objects apart near where the camera looks (so it sees them as in training); a stranger anywhere.
  static sim::OperatorOptions in_view(const sim::RgbdCamera& camera, bool near_the_middle) {
    sim::OperatorOptions o;
    o.view = sim::CameraView{camera.intrinsics(), camera.pose()};
    if (near_the_middle) o.isolate_near = Eigen::Vector2d::Zero();
    return o;
  }

  LoopStep run_cycle(int cycle) {
    CycleRecord rec;
    rec.cycle = cycle;
    disturb(rec);
    const CycleView view = look(rec);
    judge_reports(rec);
    const auto t = Clock::now();
    std::vector<TrackView> tracks = track_views(rec);
    std::map<std::uint32_t, double> confidence_of;
    for (const TrackView& v : tracks) confidence_of[v.track_id] = v.confidence();
    LoopStep step = loop_.on_view(std::move(tracks), static_cast<int>(classes_.size()));
    rec.stages.push_back({"policy", ms_since(t)});
    rec.perception_ms = ms_since(perception_start_);
    rec.decision = step.decision;
    if (step.kind == LoopStep::Kind::act) {
      rec.acted_confidence = confidence_of[step.decision.track_id];
      act(rec, view);
      step = loop_.on_result({rec.executed, !rec.corrected_to.empty()});
    } else if (rec.decision.kind == Decision::Kind::none) {
      rec.outcome = rec.decision.reason;  // nothing seen: look again (two empty views in a row end the session)
    }
    if (step.kind == LoopStep::Kind::finish) rec.outcome += (rec.outcome.empty() ? "" : "; ") + step.reason;
    result_.cycles.push_back(std::move(rec));
    return step;
  }

  // Only between two views: before the first one there is nothing the change could be told from.
  void disturb(CycleRecord& rec) {
    disturbed_from_ = disturbed_to_ = Eigen::Vector2d::Zero();
    if (rec.cycle == 1 || options_.disturb_rate <= 0 ||
        std::uniform_real_distribution<double>(0, 1)(disturb_rng_) >= options_.disturb_rate)
      return;
    const auto& victim =
        world_.objects[std::uniform_int_distribution<std::size_t>(0, world_.objects.size() - 1)(disturb_rng_)];
    const int id = victim.id;
    const Eigen::Vector2d was_at = victim.pose.translation().head<2>();
    const sim::ActionResult moved = stranger_.apply(world_, sim::Action::move(id));
    if (!moved.accepted) return;
    rec.disturbed_object = id;
    disturbed_from_ = was_at;
    disturbed_to_ = moved.new_pose->translation().head<2>();
    result_.disturbances++;
  }

  CycleView look(CycleRecord& rec) {
    auto t = Clock::now();
    // A look-again action set the viewpoint of this one view; the camera goes back home after it.
    rec.viewpoint = next_viewpoint_ ? "look-again" : "home";
    camera_.set_pose(next_viewpoint_ ? *next_viewpoint_ : home_);
    next_viewpoint_.reset();
    const sim::RgbdFrame frame = camera_.render(world_);
    rec.stages.push_back({"render", ms_since(t)});
    perception_start_ = Clock::now();  // the observation exists: from here to the chosen action
    CycleView view;
    view.cloud = sim::to_pcl_cloud(frame.cloud);
    view.object_id = frame.object_id;
    view.recognition = learning_.recogniser().recognise(view.cloud);
    rec.stages.insert(rec.stages.end(), view.recognition.stages.begin(), view.recognition.stages.end());
    rec.segmented = view.recognition.objects.size();
    t = Clock::now();
    std::vector<ObjectEvidence> evidence;
    for (const RecognisedObject& r : view.recognition.objects) evidence.push_back({r.indices, r.probabilities});
    std::vector<std::size_t> kept;  // observation object -> recognised object (one without finite points drops out)
    const scene::IntegrationResult integration =
        model_.integrate(make_observation(view.cloud, frame.world_T_camera, evidence, &kept));
    view.track_of = tracks_of_recognised(view.recognition, kept, integration.track_of_object);
    learning_.observe(view.recognition, view.track_of);
    evidence_.add_view(view.recognition, view.track_of, model_.tracks(), integration.cycle);
    rec.stages.push_back({"scene", ms_since(t)});
    return view;
  }

  // A report is about the disturbance when it places a change where the object was or went (a track sits on the
  // visible part of an object, some centimetres from its origin); any other report is a false alarm.
  void judge_reports(CycleRecord& rec) {
    bool detected = false;
    const auto near = [](const Eigen::Vector3d& p, const Eigen::Vector2d& q) { return (p.head<2>() - q).norm() <= 0.1; };
    for (const scene::UnexpectedChange& c : model_.unexpected_changes()) {
      rec.unexpected_changes.push_back(c.description);
      const bool about = rec.disturbed_object && (near(c.from, disturbed_from_) || near(c.from, disturbed_to_) ||
                                                  (c.to && near(*c.to, disturbed_to_)));
      if (about) detected = true;
      else result_.false_alarms++;
    }
    if (detected) result_.disturbances_detected++;
  }

  // The tracks on the table as the scene model holds them (the loop leaves out those refused twice).
  std::vector<TrackView> track_views(CycleRecord& rec) {
    std::vector<TrackView> tracks;
    for (const scene::Track& k : model_.tracks()) {
      if (!scene::is_active(k.status) || k.views() == 0) continue;
      TrackView v;
      v.track_id = static_cast<std::uint32_t>(k.id);
      v.position = k.position;
      const auto& b = k.belief.probabilities();
      v.belief = Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
      v.views = k.views();
      evidence_.fill(v);
      learning_.apply(v);
      rec.confidences.push_back(v.confidence());
      tracks.push_back(std::move(v));
    }
    rec.tracks = tracks.size();
    return tracks;
  }

  void act(CycleRecord& rec, const CycleView& view) {
    const int track_id = static_cast<int>(rec.decision.track_id);
    std::string why;
    const int object = sim::object_near(world_, model_.track(track_id).position.head<2>(), options_.pick_radius, &why);
    if (object != 0) {  // what the action is about, for the evaluation
      rec.object_id = object;
      rec.true_category = world_.find(object)->model.category;
      rec.scanned_object = !world_.find(object)->mesh_file.empty();
      rec.segment_objects = objects_in_segment(view, track_id);
    }
    if (rec.decision.kind == Decision::Kind::look) return look_again(rec, track_id);  // the camera moves, not the arm
    if (object == 0) {
      rec.outcome = "refused: " + why;
      return;
    }
    if (rec.decision.kind == Decision::Kind::sort) sort(rec, view, track_id, object);
    else isolate(rec, track_id, object);
  }

  void sort(CycleRecord& rec, const CycleView& view, int track_id, int object) {
    rec.bin = classes_.at(static_cast<std::size_t>(rec.decision.bin));
    rec.operator_label = learning_.told(track_id);
    if (learning_.refuses(rec.bin, rec.true_category)) {
      rec.corrected_to = rec.true_category;
      rec.outcome = "refused by the operator: it is a " + rec.true_category + " (not a " + rec.bin + ")";
      rec.learnt = learning_.correct(track_id, rec.true_category, view.recognition, view.track_of);
      return;
    }
    model_.expect_removal(track_id);
    const sim::ActionResult r = arm_.apply(world_, sim::Action::remove(object, rec.bin));
    rec.executed = r.accepted;
    if (!r.accepted) model_.clear_expectation(track_id);
    rec.correct = r.accepted && rec.bin == rec.true_category;
    rec.outcome = r.accepted ? "sorted into " + rec.bin : "refused: " + r.reason;
    if (!r.accepted) return;
    if (rec.correct) result_.correct++;
    else if (rec.bin == gpipm::learning::kUnknownClass) result_.set_aside++;
    else result_.wrong++;
  }

  void isolate(CycleRecord& rec, int track_id, int object) {
    model_.expect_move(track_id, rec.decision.restart_belief);
    const sim::ActionResult r = arm_.apply(world_, sim::Action::move(object));
    rec.executed = r.accepted;
    if (!r.accepted) model_.clear_expectation(track_id);
    result_.investigations++;
    rec.outcome = r.accepted ? "isolated" : "refused: " + r.reason;
  }

  // The arm carries the camera: the next view is from another side of the track, nothing on the table is touched.
  void look_again(CycleRecord& rec, int track_id) {
    const Eigen::Vector3d target = model_.track(track_id).position;
    next_viewpoint_ = sim::look_again_pose(home_, target, loop_.looks(static_cast<std::uint32_t>(track_id)));
    rec.executed = true;
    result_.looks++;
    rec.outcome = "looks again from another side";
  }

  sim::World world_;
  const std::vector<std::string>& classes_;
  const SessionOptions& options_;
  SortingLoop loop_;
  sim::RgbdCamera camera_;
  scene::SceneModel model_;
  sim::SimOperator arm_;
  sim::SimOperator stranger_;
  std::mt19937_64 disturb_rng_;
  SessionLearning learning_;
  EvidenceLog evidence_;
  SessionResult result_;
  const Eigen::Isometry3d home_;  // where the camera looks from between look-again actions
  std::optional<Eigen::Isometry3d> next_viewpoint_;
  Eigen::Vector2d disturbed_from_ = Eigen::Vector2d::Zero(), disturbed_to_ = Eigen::Vector2d::Zero();
  Clock::time_point perception_start_;
};

}  // namespace

int SessionResult::actions() const {
  return static_cast<int>(std::count_if(cycles.begin(), cycles.end(),
                                        [](const CycleRecord& c) { return c.decision.kind != Decision::Kind::none; }));
}

SessionResult run_session(sim::World world, const Recogniser& recogniser, std::unique_ptr<Policy> policy,
                          const std::vector<std::string>& classes, const SessionOptions& options) {
  return Session(std::move(world), recogniser, std::move(policy), classes, options).run();
}

}  // namespace gpipm::sorting
