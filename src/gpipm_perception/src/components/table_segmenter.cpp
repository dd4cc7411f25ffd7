// gpipm_perception::TableSegmenter: point cloud in (`cloud`), table plane and objects out (`objects`), with the
// duration of every stage. The workspace box is in `workspace.frame` when set (looked up on /tf at the cloud's
// stamp; a cloud without that transform is skipped with the reason logged), else in the cloud's own frame.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm/transforms.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <gpipm_interfaces/msg/segmented_objects.hpp>

#include <chrono>
#include <memory>

#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/segmentation_message.hpp"
#include "gpipm_perception/table_segmenter.hpp"
#include "gpipm_perception/perception_parameters.hpp"

namespace gpipm::perception::components {

namespace msg = gpipm_interfaces::msg;
using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

class TableSegmenter : public gpipm::Node {
 public:
  explicit TableSegmenter(const gpipm::NodeOptions& options)
      : Node("table_segmenter", options),
        parameters_(declare_segmentation_parameters(parameters())),
        workspace_frame_(declare_workspace_frame(parameters())) {
    if (!workspace_frame_.empty()) listener_ = std::make_unique<gpipm::TransformListener>(*this, transforms_);
    pub_ = create_publisher<msg::SegmentedObjects>("objects", gpipm::QoS::reliable(5));
    // Best effort accepts reliable and best-effort cloud publishers alike.
    sub_ = create_subscription<sensor_msgs::msg::PointCloud2>("cloud", gpipm::QoS::sensor_data(),
                                                 [this](const sensor_msgs::msg::PointCloud2& m) { segment(m); });
    get_logger().info("workspace box [%.2f %.2f %.2f] .. [%.2f %.2f %.2f] in %s, voxel %.3f m", parameters_.workspace_min.x(),
                      parameters_.workspace_min.y(), parameters_.workspace_min.z(), parameters_.workspace_max.x(),
                      parameters_.workspace_max.y(), parameters_.workspace_max.z(),
                      workspace_frame_.empty() ? "the cloud's frame" : workspace_frame_.c_str(), parameters_.voxel_size);
  }
  ~TableSegmenter() override { stop_callbacks(); }

 private:
  void segment(const sensor_msgs::msg::PointCloud2& in) {
    const auto start = Clock::now();
    SegmentationParameters p = parameters_;
    if (!workspace_frame_.empty()) {
      const auto stamp = gpipm::Time::from_sec_nanosec(in.header.stamp.sec, in.header.stamp.nanosec);
      std::string why;
      if (!transforms_.can_transform(workspace_frame_, in.header.frame_id, stamp, &why)) {
        get_logger().warn("skipping cloud: no transform from %s to %s (%s)", in.header.frame_id.c_str(),
                          workspace_frame_.c_str(), why.c_str());
        return;
      }
      p.camera_to_workspace = transforms_.lookup(workspace_frame_, in.header.frame_id, stamp).transform.cast<float>();
    }
    pcl::PointCloud<pcl::PointXYZRGBA>::Ptr cloud;
    try {
      cloud = to_pcl(in);
    } catch (const CloudError& e) {
      get_logger().warn("rejected cloud: %s", e.what());
      return;
    }
    const double convert_ms = milliseconds_since(start);
    const TableSegmentation result = gpipm::perception::TableSegmenter(p).segment(*cloud);
    if (result.status != last_status_) {
      get_logger().info("segmentation: %s (%s)", to_string(result.status), result.message.c_str());
      last_status_ = result.status;
    }
    const auto t_message = Clock::now();
    msg::SegmentedObjects out = to_message(result, *cloud, in.header);
    msg::StageTiming timing;
    timing.stage = "convert_input";
    timing.milliseconds = convert_ms;
    out.timings.insert(out.timings.begin(), timing);
    timing.stage = "build_message";
    timing.milliseconds = milliseconds_since(t_message);
    out.timings.push_back(timing);
    timing.stage = "segmenter_total";
    timing.milliseconds = milliseconds_since(start);
    out.timings.push_back(timing);
    pub_->publish(std::make_shared<const msg::SegmentedObjects>(std::move(out)));
  }

  const SegmentationParameters parameters_;
  const std::string workspace_frame_;
  gpipm::TransformBuffer transforms_;
  std::unique_ptr<gpipm::TransformListener> listener_;
  SegmentationStatus last_status_ = SegmentationStatus::ok;
  std::shared_ptr<gpipm::Publisher<msg::SegmentedObjects>> pub_;
  std::shared_ptr<gpipm::Subscription<sensor_msgs::msg::PointCloud2>> sub_;
};

}  // namespace gpipm::perception::components

GPIPM_REGISTER_COMPONENT_AS(gpipm_perception, TableSegmenter, gpipm::perception::components::TableSegmenter)
