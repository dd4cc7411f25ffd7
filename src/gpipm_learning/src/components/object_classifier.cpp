// gpipm_learning::ObjectClassifier: object descriptors in (`descriptors`), class hypotheses out (`hypotheses`):
// every class's probability (softmax of the latent mean by default, or Monte Carlo), the latent mean and variance,
// the label and its confidence, from a model trained by `gpipm learn train`. A message whose descriptors do not fit the model is rejected with a logged reason.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>

#include <chrono>
#include <cmath>

#include "gpipm_learning/gp_classifier.hpp"
#include "gpipm_learning/model_file.hpp"

namespace gpipm_learning {

namespace msg = gpipm_interfaces::msg;

class ObjectClassifier : public gpipm::Node {
 public:
  explicit ObjectClassifier(const gpipm::NodeOptions& options)
      : Node("object_classifier", options),
        model_(load_model(declare_parameter<std::string>("model", "", "model file written by `gpipm learn train`"))) {
    probability_.method = parse_probability_method(declare_parameter<std::string>(
        "probabilities", "mean", "mean (softmax of the latent mean, well calibrated) or monte_carlo"));
    probability_.samples = static_cast<int>(
        declare_parameter<int64_t>("samples", 1000, "Monte Carlo samples over the latent posterior per object"));
    probability_.seed = static_cast<uint64_t>(declare_parameter<int64_t>("seed", 20160, "Monte Carlo seed"));
    if (probability_.samples < 1) throw std::invalid_argument("parameter samples must be at least 1");
    pub_ = create_publisher<msg::ClassHypotheses>("hypotheses", gpipm::QoS::reliable(10));
    sub_ = create_subscription<msg::ObjectDescriptors>(
        "descriptors", gpipm::QoS::reliable(10), [this](const msg::ObjectDescriptors& m) { classify(m); });
    get_logger().info("model with %d classes, %d features, log a^2 = %.3f, log b = %.3f, probabilities: %s",
                      model_.num_classes(), model_.dimension(), model_.theta().log_signal_variance,
                      model_.theta().log_length_scale, probability_method_name(probability_.method));
  }
  ~ObjectClassifier() override { stop_callbacks(); }

 private:
  void classify(const msg::ObjectDescriptors& in) {
    const auto start = std::chrono::steady_clock::now();
    msg::ClassHypotheses out;
    out.header = in.header;
    out.timings = in.timings;
    if (!in.descriptors.empty()) {
      Eigen::MatrixXd x(static_cast<long>(in.descriptors.size()), model_.dimension());
      for (size_t i = 0; i < in.descriptors.size(); ++i) {
        const auto& d = in.descriptors[i];
        if (static_cast<int>(d.values.size()) != model_.dimension()) {
          get_logger().warn("rejected descriptors: object %u has %zu values, the model expects %d", d.object_id,
                            d.values.size(), model_.dimension());
          return;
        }
        for (int j = 0; j < model_.dimension(); ++j) {
          const float v = d.values[static_cast<size_t>(j)];
          if (!std::isfinite(v)) {
            get_logger().warn("rejected descriptors: object %u has a non-finite value at %d", d.object_id, j);
            return;
          }
          x(static_cast<long>(i), j) = v;
        }
      }
      const Prediction p = model_.predict(x, probability_);
      for (size_t i = 0; i < in.descriptors.size(); ++i) {
        const long r = static_cast<long>(i);
        msg::ClassHypothesis h;
        h.object_id = in.descriptors[i].object_id;
        h.class_names = model_.class_names();
        for (int c = 0; c < model_.num_classes(); ++c) {
          h.probabilities.push_back(p.probabilities(r, c));
          h.latent_mean.push_back(p.latent.mean(r, c));
          h.latent_variance.push_back(p.latent.covariance[i](c, c));
        }
        h.label = model_.class_names()[static_cast<size_t>(p.labels[i])];
        h.confidence = p.confidence[r];
        out.hypotheses.push_back(std::move(h));
      }
    }
    msg::StageTiming t;
    t.stage = "classify";
    t.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    out.timings.push_back(t);
    pub_->publish(std::move(out));
  }

  GpClassifier model_;
  ProbabilityOptions probability_;
  std::shared_ptr<gpipm::Publisher<msg::ClassHypotheses>> pub_;
  std::shared_ptr<gpipm::Subscription<msg::ObjectDescriptors>> sub_;
};

}  // namespace gpipm_learning

GPIPM_REGISTER_COMPONENT(gpipm_learning, ObjectClassifier)
