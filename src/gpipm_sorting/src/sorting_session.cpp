#include "gpipm_sorting/sorting_session.hpp"

#include <chrono>
#include <map>
#include <random>

#include "gpipm_learning/open_set.hpp"
#include "gpipm_scene/scene_model.hpp"
#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/pcl_cloud.hpp"
#include "gpipm_sim/rgbd_camera.hpp"
#include "gpipm_sim/sim_operator.hpp"
#include "gpipm_sorting/scene_observation.hpp"
#include "gpipm_sorting/session_learning.hpp"

namespace gpipm::sorting {

using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

}  // namespace

SessionResult run_session(sim::World world, const Recogniser& recogniser, Policy& policy,
                          const std::vector<std::string>& classes, const SessionOptions& options) {
  SessionResult result;
  result.policy = policy.name();
  result.world = world.name;
  result.objects = world.objects.size();
  sim::prepare(world);
  sim::DepthNoiseOptions noise;
  noise.enabled = options.noise;
  sim::RgbdCamera camera(sim::CameraIntrinsics{},
                         sim::default_camera_pose(world.table, options.camera_distance, options.camera_elevation,
                                                  options.camera_azimuth),
                         noise, options.seed);
  scene::SceneParameters scene_parameters = options.scene;
  scene_parameters.class_count = static_cast<int>(classes.size());
  scene::SceneModel model(scene_parameters);
  // The arm (and the stranger) put objects only where the camera sees them: out of sight they could never be sorted.
  sim::OperatorOptions in_view;
  in_view.view = sim::CameraView{camera.intrinsics(), camera.pose()};
  sim::SimOperator arm(options.seed, in_view);
  sim::SimOperator stranger(options.seed + 1, in_view);  // makes the unannounced moves
  std::mt19937_64 disturb_rng(options.seed ^ 0x5eedULL);
  std::map<int, int> investigations;
  // Tracks the operator found nothing at, twice: phantoms of the segmentation, not offered to the policy again.
  std::map<int, int> refusals;
  SessionLearning learning(recogniser, classes, options.operator_corrects, options.scene.probability_floor);
  for (int cycle = 1; cycle <= options.max_cycles && !world.objects.empty(); ++cycle) {
    CycleRecord rec;
    rec.cycle = cycle;
    Eigen::Vector2d disturbed_from = Eigen::Vector2d::Zero(), disturbed_to = Eigen::Vector2d::Zero();
    // Only between two views: before the first one there is nothing the change could be told from.
    if (cycle > 1 && options.disturb_rate > 0 &&
        std::uniform_real_distribution<double>(0, 1)(disturb_rng) < options.disturb_rate) {
      const auto& victim =
          world.objects[std::uniform_int_distribution<std::size_t>(0, world.objects.size() - 1)(disturb_rng)];
      const int id = victim.id;
      const Eigen::Vector2d was_at = victim.pose.translation().head<2>();
      const sim::ActionResult moved = stranger.apply(world, sim::Action::move(id));
      if (moved.accepted) {
        rec.disturbed_object = id;
        disturbed_from = was_at;
        disturbed_to = moved.new_pose->translation().head<2>();
        result.disturbances++;
      }
    }
    auto t = Clock::now();
    const sim::RgbdFrame frame = camera.render(world);
    rec.stages.push_back({"render", ms_since(t)});
    const auto perception_start = Clock::now();  // the observation exists: from here to the chosen action
    const pcl::PointCloud<pcl::PointXYZRGBA> cloud = sim::to_pcl_cloud(frame.cloud);
    const Recognition recognition = learning.recogniser().recognise(cloud);
    rec.stages.insert(rec.stages.end(), recognition.stages.begin(), recognition.stages.end());
    rec.segmented = recognition.objects.size();
    t = Clock::now();
    std::vector<ObjectEvidence> evidence;
    for (const RecognisedObject& r : recognition.objects) evidence.push_back({r.indices, r.probabilities});
    std::vector<std::size_t> kept;  // observation object -> recognised object (one without finite points drops out)
    const scene::IntegrationResult integration =
        model.integrate(make_observation(cloud, frame.world_T_camera, evidence, &kept));
    const std::vector<int> track_of = tracks_of_recognised(recognition, kept, integration.track_of_object);
    learning.observe(recognition, track_of);
    rec.stages.push_back({"scene", ms_since(t)});
    // A report is about the disturbance when it places a change where the object was or went (a track sits on
    // the visible part of an object, some centimetres from its origin); any other report is a false alarm.
    bool detected = false;
    for (const scene::UnexpectedChange& c : model.unexpected_changes()) {
      rec.unexpected_changes.push_back(c.description);
      const auto near = [](const Eigen::Vector3d& p, const Eigen::Vector2d& q) { return (p.head<2>() - q).norm() <= 0.1; };
      const bool about = rec.disturbed_object &&
                         (near(c.from, disturbed_from) || near(c.from, disturbed_to) || (c.to && near(*c.to, disturbed_to)));
      if (about) detected = true;
      else result.false_alarms++;
    }
    if (detected) result.disturbances_detected++;
    t = Clock::now();
    std::vector<TrackView> tracks;
    for (const scene::Track& k : model.tracks()) {
      if (!scene::is_active(k.status) || k.views() == 0 || refusals[k.id] >= 2) continue;
      TrackView v;
      v.track_id = static_cast<std::uint32_t>(k.id);
      v.position = k.position;
      const auto& b = k.belief.probabilities();
      v.belief = Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
      v.investigations = investigations[k.id];
      learning.apply(v);
      rec.confidences.push_back(v.confidence());
      tracks.push_back(std::move(v));
    }
    rec.tracks = tracks.size();
    rec.decision = policy.choose(tracks, static_cast<int>(classes.size()));
    rec.stages.push_back({"policy", ms_since(t)});
    rec.perception_ms = ms_since(perception_start);
    if (rec.decision.kind == Decision::Kind::none) {
      // The model sees nothing on a table that is not empty: look again (the cycle limit ends a blind session).
      rec.outcome = rec.decision.reason;
      result.cycles.push_back(std::move(rec));
      continue;
    }
    const int track_id = static_cast<int>(rec.decision.track_id);
    const scene::Track& track = model.track(track_id);
    std::string why;
    const int object = sim::object_near(world, track.position.head<2>(), options.pick_radius, &why);
    if (object == 0) {
      rec.outcome = "refused: " + why;
      refusals[track_id]++;
      result.cycles.push_back(std::move(rec));
      continue;
    }
    rec.object_id = object;
    rec.true_category = world.find(object)->model.category;
    if (rec.decision.kind == Decision::Kind::sort) {
      rec.bin = classes.at(static_cast<std::size_t>(rec.decision.bin));
      rec.operator_label = learning.told(track_id);
      if (learning.refuses(rec.bin, rec.true_category)) {
        rec.corrected_to = rec.true_category;
        rec.outcome = "refused by the operator: it is a " + rec.true_category + " (not a " + rec.bin + ")";
        rec.learnt = learning.correct(track_id, rec.true_category, recognition, track_of);
        result.cycles.push_back(std::move(rec));
        continue;
      }
      model.expect_removal(track_id);
      const sim::ActionResult r = arm.apply(world, sim::Action::remove(object, rec.bin));
      rec.executed = r.accepted;
      if (!r.accepted) model.clear_expectation(track_id);
      rec.correct = r.accepted && rec.bin == rec.true_category;
      rec.outcome = r.accepted ? "sorted into " + rec.bin : "refused: " + r.reason;
      if (r.accepted) (rec.correct ? result.correct : rec.bin == gpipm_learning::kUnknownClass ? result.set_aside : result.wrong)++;
    } else {
      model.expect_move(track_id);
      const sim::ActionResult r = arm.apply(world, sim::Action::move(object));
      rec.executed = r.accepted;
      if (!r.accepted) model.clear_expectation(track_id);
      investigations[track_id]++;
      result.investigations++;
      rec.outcome = r.accepted ? "isolated" : "refused: " + r.reason;
    }
    result.cycles.push_back(std::move(rec));
  }
  result.left = world.objects.size();
  result.corrections = learning.corrections();
  result.views_learnt = learning.views_learnt();
  return result;
}

}  // namespace gpipm::sorting
