// gpipm_sim::SimOperator: owns the simulated world and changes it as an arm (or a person) would. It publishes the
// world as YAML on `world` (latched: every RgbdSensor renders the latest), executes each SortingAction received on
// `action` on the object nearest to the action's target point (SORT: into the named bin; ISOLATE: to a free spot;
// NONE: nothing) and answers on `result`, with the reason when it refuses. LOOK_AGAIN touches nothing: the arm
// carries the camera, and points it at the target from another side (look_again_pose from the camera's home) for
// the next view; that pose goes out on `camera_pose` (world_T_camera) for the RgbdSensor to render it from.
// A message on `disturb` ("move <id>" or "remove <id>") changes the world without being asked, to test how the
// rest notices. A message "round N" on `new_world` replaces the table: a world generated from seed + N - 1 (or the
// world file again).
// Generated and isolated objects go only where the camera (camera_distance, camera_elevation and camera_azimuth,
// which must be the RgbdSensor's) sees them whole; keep_in_view: false places them anywhere on the table.
// world_preset (benign, cluttered, ycb, cluttered_ycb) generates the evaluation's worlds instead. A seed whose
// objects cannot be placed is drawn again (another seed, then fewer objects) with a warning: no round is lost.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm/transforms.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <std_msgs/msg/string.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <limits>
#include <sstream>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/sim_operator.hpp"
#include "gpipm_sim/viewpoints.hpp"
#include "gpipm_sim/world_draw.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sim/world_presets.hpp"
#include "gpipm_sim/ycb_catalog.hpp"
#include "gpipm_sim/world_yaml.hpp"

namespace gpipm::sim {

namespace msg = gpipm_interfaces::msg;
namespace sim = gpipm::sim;

class SimOperatorNode : public gpipm::Node {
 public:
  explicit SimOperatorNode(const gpipm::NodeOptions& options) : Node("sim_operator", options) {
    const auto file = declare_parameter<std::string>("world_file", "", "world YAML; empty: generate from seed");
    const int64_t seed = declare_parameter<int64_t>("seed", 1, "seed of the generated world and of the operator");
    const int64_t objects = declare_parameter<int64_t>("objects", 6, "objects in a generated world");
    const auto categories = declare_parameter<std::vector<std::string>>(
        "categories", {}, "categories of a generated world (equal shares); empty: all built-in ones");
    pick_radius_ = declare_parameter<double>("pick_radius", 0.08, "an action's target must be this close (m)");
    // Where the robot's camera is (as the RgbdSensor's distance, elevation and azimuth): generated objects and
    // isolated ones are put where it sees them whole.
    const bool keep_in_view = declare_parameter<bool>(
        "keep_in_view", true, "place generated and isolated objects only where the camera sees them whole");
    const double distance = declare_parameter<double>("camera_distance", 0.9, "the sensor's distance, metres");
    const double elevation = declare_parameter<double>("camera_elevation", 50.0, "the sensor's elevation, degrees");
    const double azimuth = declare_parameter<double>("camera_azimuth", 0.0, "the sensor's azimuth, degrees");
    const auto preset = declare_parameter<std::string>(
        "world_preset", "", "evaluation worlds: benign, cluttered, ycb or cluttered_ycb; empty: as before presets");
    if (objects < 1 || objects > 30) throw std::invalid_argument("parameter objects must be in [1, 30]");
    home_ = {distance, elevation, azimuth};
    world_file_ = file;
    seed_ = static_cast<uint64_t>(seed);
    objects_ = static_cast<int>(objects);
    for (const auto& c : categories) mix_[c] = 1.0;
    if (keep_in_view) generator_.view = sim::default_camera_view(generator_.table, distance, elevation, azimuth);
    if (!preset.empty()) generator_ = preset_options(preset, generator_.view);
    world_ = make_world(seed_);
    sim::OperatorOptions arm;
    if (keep_in_view) arm.view = sim::default_camera_view(world_.table, distance, elevation, azimuth);  // a world file's table may differ from the generator's
    operator_.emplace(static_cast<uint64_t>(seed), arm);
    world_pub_ = create_publisher<std_msgs::msg::String>("world", gpipm::QoS::latched());
    result_pub_ = create_publisher<msg::ActionResult>("result", gpipm::QoS::reliable(10));
    camera_pose_pub_ = create_publisher<geometry_msgs::msg::TransformStamped>("camera_pose", gpipm::QoS::reliable(10));
    action_sub_ = create_subscription<msg::SortingAction>("action", gpipm::QoS::reliable(10),
                                                          [this](const msg::SortingAction& a) { on_action(a); });
    disturb_sub_ = create_subscription<std_msgs::msg::String>("disturb", gpipm::QoS::reliable(10),
                                                    [this](const std_msgs::msg::String& m) { on_disturb(m.data); });
    new_world_sub_ = create_subscription<std_msgs::msg::String>("new_world", gpipm::QoS::reliable(10),
                                                      [this](const std_msgs::msg::String& m) { on_new_world(m.data); });
    publish_world();
    get_logger().info("world '%s' with %zu objects on a %.2f x %.2f m table", world_.name.c_str(),
                      world_.objects.size(), world_.table.size.x(), world_.table.size.y());
  }

 private:
  // A preset's options for this camera; throws std::invalid_argument naming the parameter.
  static sim::WorldGeneratorOptions preset_options(const std::string& preset,
                                                   const std::optional<sim::CameraView>& view) {
    if (!view) throw std::invalid_argument("parameter world_preset '" + preset + "' needs keep_in_view: true");
    try {
      return sim::world_preset(preset, sim::ycb_directory(), *view);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("parameter world_preset: ") + e.what());
    }
  }

  // Never fails for bad luck with the seed: the demo's rounds go on (with a warning saying what was drawn).
  sim::World make_world(uint64_t seed) {
    if (!world_file_.empty()) return sim::load_world(world_file_);
    sim::DrawnWorld drawn = sim::draw_world(seed, objects_, mix_, generator_);
    if (!drawn.note.empty()) get_logger().warn("new world: %s", drawn.note.c_str());
    return std::move(drawn.world);
  }

  void on_new_world(const std::string& command) {
    std::istringstream in(command);
    std::string word;
    long long round = 0;
    if (!(in >> word >> round) || word != "round" || round < 1) {
      get_logger().error("new_world: expected 'round <N>' (N >= 1), got '%s'", command.c_str());
      return;
    }
    try {
      world_ = make_world(seed_ + static_cast<uint64_t>(round) - 1);
    } catch (const std::exception& e) {
      get_logger().error("new_world '%s': %s", command.c_str(), e.what());
      return;
    }
    looks_.clear();  // the new table's tracks are new
    get_logger().info("round %lld: world '%s' with %zu objects", round, world_.name.c_str(), world_.objects.size());
    publish_world();
  }

  void publish_world() {
    std_msgs::msg::String m;
    m.data = sim::world_to_yaml(world_);
    world_pub_->publish(std::move(m));
  }

  void on_action(const msg::SortingAction& a) {
    // A repeat (the coordinator lost touch while the action was in flight) is answered, not executed again.
    if (const auto done = results_.find(a.action_id); done != results_.end()) {
      get_logger().info("action %llu again: answering with its result", static_cast<unsigned long long>(a.action_id));
      result_pub_->publish(msg::ActionResult(done->second));
      return;
    }
    msg::ActionResult r;
    r.header = a.header;
    r.action_id = a.action_id;
    r.track_id = a.track_id;
    using K = msg::SortingAction;
    if (a.kind == K::LOOK_AGAIN) return answer(a, look_again(a, r));
    if (a.kind == K::NONE) {
      r.success = true;
      r.message = "nothing to do";
      result_pub_->publish(std::move(r));
      return;
    }
    if (a.kind != K::SORT && a.kind != K::ISOLATE) {
      r.success = false;
      r.message = "unknown action kind " + std::to_string(a.kind);
      result_pub_->publish(std::move(r));
      return;
    }
    std::string why;
    const int id = sim::object_near(world_, {a.target.x, a.target.y}, pick_radius_, &why);
    if (id == 0) {
      r.success = false;
      r.message = why;
    } else {
      const sim::WorldObject* o = world_.find(id);
      const std::string category = o->model.category;
      const auto result = operator_->apply(world_, a.kind == K::SORT ? sim::Action::remove(id, a.bin) : sim::Action::move(id));
      r.success = result.accepted;
      r.message = result.accepted ? (a.kind == K::SORT ? "sorted object " + std::to_string(id) + " (" + category +
                                                             ") into bin " + a.bin
                                                       : "isolated object " + std::to_string(id) + " (" + category + ")")
                                  : result.reason;
      if (result.accepted) publish_world();
    }
    answer(a, std::move(r));
  }

  // The camera looks at the target from the k-th side (k: looks at this track so far), once; the world stays.
  msg::ActionResult look_again(const msg::SortingAction& a, msg::ActionResult r) {
    const Eigen::Isometry3d home = sim::default_camera_pose(world_.table, home_.distance, home_.elevation, home_.azimuth);
    const Eigen::Vector3d target(a.target.x, a.target.y, a.target.z);
    gpipm::StampedTransform pose;
    pose.parent = "world";
    pose.child = "camera";
    pose.stamp = now();
    pose.transform = sim::look_again_pose(home, target, looks_[a.track_id]++);
    camera_pose_pub_->publish(gpipm::to_msg(pose));  // before the result: the next trigger comes after it
    const Eigen::Vector3d eye = pose.transform.translation();
    char text[160];
    std::snprintf(text, sizeof text, "looked again at track %u from (%.2f, %.2f, %.2f) m; nothing touched", a.track_id,
                  eye.x(), eye.y(), eye.z());
    r.success = true;
    r.message = text;
    return r;
  }

  void answer(const msg::SortingAction& a, msg::ActionResult r) {
    get_logger().info("action %llu: %s", static_cast<unsigned long long>(a.action_id), r.message.c_str());
    results_[a.action_id] = r;
    // Only an action in flight is ever repeated: the last answers are enough, and a long session stays bounded.
    while (results_.size() > 64) results_.erase(results_.begin());
    result_pub_->publish(std::move(r));
  }

  void on_disturb(const std::string& command) {
    std::istringstream in(command);
    std::string verb;
    int id = 0;
    if (!(in >> verb >> id) || (verb != "move" && verb != "remove")) {
      get_logger().error("disturb: expected 'move <id>' or 'remove <id>', got '%s'", command.c_str());
      return;
    }
    const auto result = operator_->apply(world_, verb == "move" ? sim::Action::move(id) : sim::Action::remove(id, "elsewhere"));
    if (!result.accepted) {
      get_logger().error("disturb '%s' refused: %s", command.c_str(), result.reason.c_str());
      return;
    }
    get_logger().info("disturbed the world: %s", command.c_str());
    publish_world();
  }

  std::string world_file_;
  uint64_t seed_ = 1;
  int objects_ = 6;
  sim::CategoryMix mix_;
  sim::WorldGeneratorOptions generator_;
  sim::World world_;
  std::optional<sim::SimOperator> operator_;
  double pick_radius_ = 0.08;
  struct { double distance, elevation, azimuth; } home_{0.9, 50.0, 0.0};  // the camera's home, as the sensor's
  std::map<uint32_t, int> looks_;  // looks again per track of this table
  std::shared_ptr<gpipm::Publisher<geometry_msgs::msg::TransformStamped>> camera_pose_pub_;
  std::shared_ptr<gpipm::Publisher<std_msgs::msg::String>> world_pub_;
  std::shared_ptr<gpipm::Publisher<msg::ActionResult>> result_pub_;
  std::map<uint64_t, msg::ActionResult> results_;  // every answer given, by action id
  std::shared_ptr<gpipm::Subscription<msg::SortingAction>> action_sub_;
  std::shared_ptr<gpipm::Subscription<std_msgs::msg::String>> disturb_sub_;
  std::shared_ptr<gpipm::Subscription<std_msgs::msg::String>> new_world_sub_;
};

}  // namespace gpipm::sim

GPIPM_REGISTER_COMPONENT_AS(gpipm_sim, SimOperator, gpipm::sim::SimOperatorNode)
