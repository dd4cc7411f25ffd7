// gpipm_sorting::SceneModel: the OctoMap scene model as a component. For every view it pairs the cloud
// (`points`), its segmentation (`objects`) and their classification (`hypotheses`) by the cloud's stamp, moves
// the cloud into the world frame (the transform at the cloud's stamp: /tf_static, or /tf for a camera the arm
// moved), integrates it, and publishes `state`: every track with its status and fused class belief, and the
// unexpected changes of this view. Sorting actions seen on `action` are announced to the model (expected removal
// or move); a refused one (on `result`) is withdrawn.
// The octree is written to `save_map` (.bt) when the component is unloaded, if a path is given. With
// `semantic_dir`, each view's cloud is also written there coloured by the fused category of its objects
// (gpipm_viz palette) as cycle_NNN.pcd and cycle_NNN.png, labels and confidences drawn. A message on `reset` (a new
// table: the coordinator's next round) starts an empty model.
// The operator's corrections: an ActionResult on `correction` (the coordinator's result topic) refused with "it is
// a CAT" (operator_dialogue.hpp) makes CAT the track's belief from then on, and `labelled` (ClassHypotheses: the
// stamp of the view the track was last seen in, its object id there, the label) tells the ObjectClassifier what
// to learn.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm/transform_buffer.hpp>
#include <gpipm/transforms.hpp>
#include <gpipm_interfaces/msg/action_result.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <gpipm_interfaces/msg/scene_state.hpp>
#include <gpipm_interfaces/msg/segmented_objects.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>
#include <std_msgs/msg/string.hpp>

#include <cstdio>
#include <deque>
#include <map>

#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_scene/scene_model.hpp"
#include "gpipm_viz/semantic_cloud.hpp"
#include "gpipm_viz/png_file.hpp"
#include "gpipm_viz/semantic_image.hpp"
#include "gpipm_sorting/operator_dialogue.hpp"
#include "gpipm_sorting/operator_labels.hpp"
#include "gpipm_sorting/scene_observation.hpp"

namespace gpipm::sorting {

namespace msg = gpipm_interfaces::msg;
namespace scene = gpipm::scene;

namespace {

int64_t stamp_key(const builtin_interfaces::msg::Time& t) { return int64_t{t.sec} * 1000000000 + t.nanosec; }

uint8_t status_code(scene::TrackStatus s) {
  switch (s) {
    case scene::TrackStatus::present: return msg::ObjectTrack::STATUS_PRESENT;
    case scene::TrackStatus::investigating: return msg::ObjectTrack::STATUS_INVESTIGATING;
    case scene::TrackStatus::removed: return msg::ObjectTrack::STATUS_REMOVED;
    case scene::TrackStatus::moved: return msg::ObjectTrack::STATUS_MOVED;
    case scene::TrackStatus::vanished: return msg::ObjectTrack::STATUS_VANISHED;
  }
  return msg::ObjectTrack::STATUS_PRESENT;
}

}  // namespace

class SceneModelNode : public gpipm::Node {
 public:
  explicit SceneModelNode(const gpipm::NodeOptions& options) : Node("scene_model", options), tf_(*this, buffer_) {
    world_frame_ = declare_parameter<std::string>("world_frame", "world", "frame the scene is kept in");
    save_map_ = declare_parameter<std::string>("save_map", "", "write the octree (.bt) here when unloaded");
    semantic_dir_ = declare_parameter<std::string>(
        "semantic_dir", "", "write each view's cloud coloured by category here (cycle_NNN.pcd, .png); empty: none");
    uncertain_below_ = declare_parameter<double>("semantic_uncertain_below", 0.0,
                                                 "objects below this confidence are drawn grey in those pictures");
    scene::SceneParameters p;
    p.resolution = declare_parameter<double>("resolution", p.resolution, "voxel edge, metres");
    p.gate_distance = declare_parameter<double>("gate_distance", p.gate_distance, "association gate, metres");
    parameters_ = p;
    model_.emplace(p);
    state_pub_ = create_publisher<msg::SceneState>("state", gpipm::QoS::reliable(10));
    // The three parts of a view arrive in any order (the 5 MB cloud often after the small hypotheses computed
    // from it): each is kept by its stamp until the view is complete.
    points_sub_ = create_subscription<sensor_msgs::msg::PointCloud2>("points", gpipm::QoS::reliable(3), [this](const sensor_msgs::msg::PointCloud2& m) {
      keep(clouds_, stamp_key(m.header.stamp), m);
      try_integrate(stamp_key(m.header.stamp));
    });
    objects_sub_ = create_subscription<msg::SegmentedObjects>("objects", gpipm::QoS::reliable(5),
                                                              [this](const msg::SegmentedObjects& m) {
                                                                keep(objects_, stamp_key(m.header.stamp), m);
                                                                try_integrate(stamp_key(m.header.stamp));
                                                              });
    hypotheses_sub_ = create_subscription<msg::ClassHypotheses>("hypotheses", gpipm::QoS::reliable(5),
                                                                [this](const msg::ClassHypotheses& m) {
                                                                  keep(hypotheses_, stamp_key(m.header.stamp), m);
                                                                  try_integrate(stamp_key(m.header.stamp));
                                                                });
    action_sub_ = create_subscription<msg::SortingAction>("action", gpipm::QoS::reliable(10),
                                                          [this](const msg::SortingAction& a) { on_action(a); });
    result_sub_ = create_subscription<msg::ActionResult>("result", gpipm::QoS::reliable(10),
                                                         [this](const msg::ActionResult& r) { on_result(r); });
    labelled_pub_ = create_publisher<msg::ClassHypotheses>("labelled", gpipm::QoS::reliable(10));
    correction_sub_ = create_subscription<msg::ActionResult>("correction", gpipm::QoS::reliable(10),
                                                             [this](const msg::ActionResult& r) { on_correction(r); });
    reset_sub_ = create_subscription<std_msgs::msg::String>("reset", gpipm::QoS::reliable(10), [this](const std_msgs::msg::String& m) {
      model_.emplace(parameters_);
      labels_.clear();
      clouds_.clear();
      objects_.clear();
      hypotheses_.clear();
      pending_.clear();
      get_logger().info("scene reset (%s): an empty model", m.data.c_str());
    });
  }

  ~SceneModelNode() override {
    if (save_map_.empty()) return;
    try {
      model_->save(save_map_);
      std::fprintf(stderr, "[scene_model] wrote the octree to %s\n", save_map_.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[scene_model] %s\n", e.what());
    }
  }

 private:
  template <class T>
  static void keep(std::map<int64_t, T>& by_stamp, int64_t key, const T& m) {
    by_stamp[key] = m;
    while (by_stamp.size() > 4) by_stamp.erase(by_stamp.begin());
  }

  void try_integrate(int64_t key) {
    const auto cloud = clouds_.find(key);
    const auto objects = objects_.find(key);
    const auto hypotheses = hypotheses_.find(key);
    if (cloud == clouds_.end() || objects == objects_.end() || hypotheses == hypotheses_.end()) return;
    try {
      integrate(cloud->second, objects->second, hypotheses->second);
    } catch (const std::exception& e) {
      get_logger().error("view at %lld ns rejected: %s", static_cast<long long>(key), e.what());
    }
    // This view and every older, incomplete one are done with.
    clouds_.erase(clouds_.begin(), std::next(cloud));
    objects_.erase(objects_.begin(), std::next(objects));
    hypotheses_.erase(hypotheses_.begin(), std::next(hypotheses));
  }

  void integrate(const sensor_msgs::msg::PointCloud2& cloud_msg, const msg::SegmentedObjects& seg, const msg::ClassHypotheses& h) {
    const auto cloud = gpipm::perception::to_pcl(cloud_msg);
    // At the cloud's stamp: a camera on the arm (a look-again view) is somewhere else for each frame.
    const gpipm::StampedTransform t = buffer_.lookup(
        world_frame_, cloud_msg.header.frame_id,
        gpipm::Time::from_sec_nanosec(cloud_msg.header.stamp.sec, cloud_msg.header.stamp.nanosec));
    std::map<uint32_t, const msg::ClassHypothesis*> by_object;
    for (const auto& x : h.hypotheses) by_object[x.object_id] = &x;
    std::vector<gpipm::sorting::ObjectEvidence> evidence;
    std::vector<uint32_t> evidence_ids;  // parallel to evidence: the segment's object id
    for (const auto& o : seg.objects) {
      const auto it = by_object.find(o.id);
      if (it == by_object.end()) continue;  // not classified (no usable points): nothing to fuse
      if (class_names_.empty()) class_names_ = it->second->class_names;
      gpipm::sorting::ObjectEvidence e;
      e.indices.assign(o.indices.begin(), o.indices.end());
      e.probabilities = Eigen::Map<const Eigen::VectorXd>(it->second->probabilities.data(),
                                                          static_cast<Eigen::Index>(it->second->probabilities.size()));
      evidence.push_back(std::move(e));
      evidence_ids.push_back(o.id);
    }
    std::vector<std::size_t> kept;  // observation object -> evidence entry (objects without finite points drop out)
    const auto result = model_->integrate(gpipm::sorting::make_observation(*cloud, t.transform, evidence, &kept));
    std::vector<uint32_t> ids;
    for (std::size_t k : kept) ids.push_back(evidence_ids[k]);
    labels_.note_view(stamp_key(cloud_msg.header.stamp), ids, result.track_of_object);
    msg::SceneState s;
    s.header = cloud_msg.header;
    s.header.frame_id = world_frame_;
    s.cycle = static_cast<uint32_t>(result.cycle);
    for (const scene::Track& k : model_->tracks()) {
      msg::ObjectTrack o;
      o.track_id = static_cast<uint32_t>(k.id);
      o.status = status_code(k.status);
      o.position.x = k.position.x();
      o.position.y = k.position.y();
      o.position.z = k.position.z();
      o.extent.x = k.box.size.x();
      o.extent.y = k.box.size.y();
      o.extent.z = k.box.size.z();
      o.occupied_voxels = static_cast<uint32_t>(k.voxels.size());
      o.class_names = class_names_;
      o.belief = k.belief.probabilities();
      const int best = k.belief.most_likely();
      o.label = best >= 0 && best < static_cast<int>(class_names_.size()) ? class_names_[best] : "";
      o.confidence = k.belief.confidence();
      o.observations = static_cast<uint32_t>(k.views());
      if (const int told = labels_.told(k.id); told >= 0) {  // the operator's word over the classifier's
        o.belief.assign(class_names_.size(), 0.0);
        o.belief[static_cast<std::size_t>(told)] = 1.0;
        o.label = class_names_[static_cast<std::size_t>(told)];
        o.confidence = 1.0;
      }
      s.tracks.push_back(std::move(o));
    }
    for (const auto& c : model_->unexpected_changes()) {
      s.unexpected_changes.push_back(static_cast<uint32_t>(c.track_id));
      get_logger().warn("unexpected change: %s", c.description.c_str());
    }
    state_pub_->publish(std::move(s));
    if (!semantic_dir_.empty()) write_semantic_view(*cloud, evidence, kept, result);  // after the state: not on the cycle's path
  }

  void write_semantic_view(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                           const std::vector<gpipm::sorting::ObjectEvidence>& evidence,
                           const std::vector<std::size_t>& kept, const scene::IntegrationResult& result) {
    std::vector<gpipm::viz::LabelledObject> objects;
    for (std::size_t k = 0; k < kept.size() && k < result.track_of_object.size(); ++k) {
      const scene::Track* track = model_->find(result.track_of_object[k]);
      if (!track) continue;
      gpipm::viz::LabelledObject o;
      o.indices = evidence[kept[k]].indices;
      const int best = track->belief.most_likely();
      o.category = best >= 0 && best < static_cast<int>(class_names_.size()) ? class_names_[best] : "?";
      o.confidence = track->belief.confidence();
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int i : o.indices) sum += cloud.points[static_cast<std::size_t>(i)].getVector3fMap();
      if (!o.indices.empty()) o.centroid = sum / static_cast<float>(o.indices.size());
      objects.push_back(std::move(o));
    }
    char base[32];
    std::snprintf(base, sizeof base, "/cycle_%03llu", static_cast<unsigned long long>(result.cycle));
    try {
      const auto coloured = gpipm::viz::colour_by_category(cloud, objects, uncertain_below_);
      gpipm::viz::write_semantic_pcd(semantic_dir_ + base + ".pcd", coloured);
      gpipm::viz::write_png(gpipm::viz::render_semantic_image(
                                coloured, objects,
                                "view " + std::to_string(result.cycle) + ": " + std::to_string(objects.size()) + " objects",
                                uncertain_below_),
                            semantic_dir_ + base + ".png");
    } catch (const std::exception& e) {
      get_logger().error("semantic picture of view %llu: %s", static_cast<unsigned long long>(result.cycle), e.what());
    }
  }

  void on_action(const msg::SortingAction& a) {
    try {
      if (a.kind == msg::SortingAction::SORT) model_->expect_removal(static_cast<int>(a.track_id));
      else if (a.kind == msg::SortingAction::ISOLATE) model_->expect_move(static_cast<int>(a.track_id));
      else return;
      pending_[a.action_id] = static_cast<int>(a.track_id);
    } catch (const std::exception& e) {
      get_logger().error("action %llu: %s", static_cast<unsigned long long>(a.action_id), e.what());
    }
  }

  void on_result(const msg::ActionResult& r) {
    const auto it = pending_.find(r.action_id);
    if (it == pending_.end()) return;
    if (!r.success) {
      try {
        model_->clear_expectation(it->second);
      } catch (const std::exception&) {
      }
    }
    pending_.erase(it);
  }

  void on_correction(const msg::ActionResult& r) {
    if (r.success) return;
    const std::string label = gpipm::sorting::parse_correction(r.message);
    if (label.empty()) return;
    try {
      const auto seen = labels_.correct(static_cast<int>(r.track_id), label, class_names_);
      if (!seen) {
        get_logger().warn("track %u is a %s, says the operator, but it was never seen: nothing to learn", r.track_id,
                          label.c_str());
        return;
      }
      msg::ClassHypotheses out;
      out.header.stamp.sec = static_cast<int32_t>(seen->stamp_ns / 1000000000);
      out.header.stamp.nanosec = static_cast<uint32_t>(seen->stamp_ns % 1000000000);
      msg::ClassHypothesis h;
      h.object_id = seen->object_id;
      h.class_names = class_names_;
      for (const auto& c : class_names_) h.probabilities.push_back(c == label ? 1.0 : 0.0);
      h.label = label;
      h.confidence = 1.0;
      out.hypotheses.push_back(std::move(h));
      labelled_pub_->publish(std::move(out));
      get_logger().info("track %u is a %s, says the operator: object %u of the view at %lld ns sent to be learnt",
                        r.track_id, label.c_str(), seen->object_id, static_cast<long long>(seen->stamp_ns));
    } catch (const std::exception& e) {
      get_logger().warn("%s", e.what());
    }
  }

  std::string world_frame_, save_map_, semantic_dir_;
  double uncertain_below_ = 0.0;
  gpipm::TransformBuffer buffer_;
  gpipm::TransformListener tf_;
  scene::SceneParameters parameters_;
  std::optional<scene::SceneModel> model_;
  std::vector<std::string> class_names_;
  std::map<int64_t, sensor_msgs::msg::PointCloud2> clouds_;
  std::map<int64_t, msg::SegmentedObjects> objects_;
  std::map<int64_t, msg::ClassHypotheses> hypotheses_;
  std::map<uint64_t, int> pending_;  // action id -> track id
  gpipm::sorting::OperatorLabels labels_;
  std::shared_ptr<gpipm::Publisher<msg::ClassHypotheses>> labelled_pub_;
  std::shared_ptr<gpipm::Subscription<msg::ActionResult>> correction_sub_;
  std::shared_ptr<gpipm::Publisher<msg::SceneState>> state_pub_;
  std::shared_ptr<gpipm::Subscription<sensor_msgs::msg::PointCloud2>> points_sub_;
  std::shared_ptr<gpipm::Subscription<msg::SegmentedObjects>> objects_sub_;
  std::shared_ptr<gpipm::Subscription<msg::ClassHypotheses>> hypotheses_sub_;
  std::shared_ptr<gpipm::Subscription<msg::SortingAction>> action_sub_;
  std::shared_ptr<gpipm::Subscription<msg::ActionResult>> result_sub_;
  std::shared_ptr<gpipm::Subscription<std_msgs::msg::String>> reset_sub_;
};

}  // namespace gpipm::sorting

GPIPM_REGISTER_COMPONENT_AS(gpipm_sorting, SceneModel, gpipm::sorting::SceneModelNode)
