// gpipm_perception::ObjectDescriber: segmented objects in (`objects`), one bag-of-words descriptor per object out
// (`descriptors`), from each object's own points: voxel grid, normals, FPFH, nearest codebook word, pooling, L2.
// The segmenter's stage timings are passed on with this component's own appended.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>
#include <gpipm_interfaces/msg/segmented_objects.hpp>

#include <chrono>
#include <stdexcept>

#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/object_description.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/perception_parameters.hpp"

namespace gpipm::perception::components {

namespace msg = gpipm_interfaces::msg;
using Clock = std::chrono::steady_clock;

class ObjectDescriber : public gpipm::Node {
 public:
  explicit ObjectDescriber(const gpipm::NodeOptions& options)
      : Node("object_describer", options),
        parameters_(declare_description_parameters(parameters())),
        codebook_(load_codebook(parameters_.codebook)),
        features_(parameters_.fpfh) {
    pub_ = create_publisher<msg::ObjectDescriptors>("descriptors", gpipm::QoS::reliable(5));
    sub_ = create_subscription<msg::SegmentedObjects>("objects", gpipm::QoS::reliable(5),
                                                      [this](const msg::SegmentedObjects& m) { describe(m); });
    get_logger().info("codebook %s: %d words of %d; FPFH radius %.3f m, %s pooling", parameters_.codebook.c_str(),
                      codebook_.words(), codebook_.dimension(), parameters_.fpfh.feature_radius,
                      parameters_.pooling == Pooling::max ? "max" : "sum");
  }
  ~ObjectDescriber() override { stop_callbacks(); }

 private:
  static Codebook load_codebook(const std::string& path) {
    if (path.empty()) throw std::invalid_argument("parameter codebook is required (a file from gpipm segment --learn-codebook)");
    return Codebook::load(path);
  }

  void describe(const msg::SegmentedObjects& in) {
    const auto start = Clock::now();
    msg::ObjectDescriptors out;
    out.header = in.header;
    out.timings = in.timings;
    double fpfh_ms = 0, encode_ms = 0;
    for (const msg::SegmentedObject& object : in.objects) {
      msg::ObjectDescriptor d;
      d.object_id = object.id;
      try {
        const ObjectCode c = describe_object(*to_pcl(object.points), parameters_.voxel_size, features_, codebook_,
                                             parameters_.pooling);
        fpfh_ms += c.fpfh_milliseconds;
        encode_ms += c.encode_milliseconds;
        if (c.fpfh_rows == 0) get_logger().warn("object %u: no point had enough neighbours for FPFH", object.id);
        d.values.assign(c.code.data(), c.code.data() + c.code.size());
      } catch (const CloudError& e) {
        get_logger().warn("object %u skipped: %s", object.id, e.what());
        continue;
      }
      out.descriptors.push_back(std::move(d));
    }
    for (const auto& [stage, ms] : {std::pair<const char*, double>{"fpfh", fpfh_ms}, {"encode", encode_ms},
                                    {"describer_total", std::chrono::duration<double, std::milli>(Clock::now() - start).count()}}) {
      msg::StageTiming t;
      t.stage = stage;
      t.milliseconds = ms;
      out.timings.push_back(t);
    }
    pub_->publish(std::make_shared<const msg::ObjectDescriptors>(std::move(out)));
  }

  const DescriptionParameters parameters_;
  const Codebook codebook_;
  const FpfhFeatures features_;
  std::shared_ptr<gpipm::Publisher<msg::ObjectDescriptors>> pub_;
  std::shared_ptr<gpipm::Subscription<msg::SegmentedObjects>> sub_;
};

}  // namespace gpipm::perception::components

GPIPM_REGISTER_COMPONENT_AS(gpipm_perception, ObjectDescriber, gpipm::perception::components::ObjectDescriber)
