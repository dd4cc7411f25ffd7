// gpipm_learning::ObjectClassifier: object descriptors in (`descriptors`), class hypotheses out (`hypotheses`), from a
// model file written by `gpipm learn train`, of either kind:
// - a GP model: every class's probability (softmax of the latent mean by default, or Monte Carlo: parameters
//   `probabilities`, `samples`, `seed`), the latent mean and variance of every class, the label and its confidence;
// - an SVM model: every class's probability (libsvm's Platt-scaled pairwise probabilities, coupled), the label and
//   its confidence; latent_mean and latent_variance are left empty (an SVM has no latent function), and the
//   probability parameters are ignored.
// The label is the class with the highest probability and the confidence that probability. A message whose
// descriptors do not fit the model is rejected with a logged reason.
// Open set (GP models, open_set.hpp): with `unknown_threshold` > 0, or `unknown_calibration` naming the training
// CSV to calibrate the threshold from at load, the class names end in "unknown" and its probability is that the
// object is unlike every known class; the label is "unknown" when that is the most likely. The "unknown" entry of
// latent_mean is 0 and of latent_variance the novelty score (mean latent variance over a^2) the decision came from.
// Learning from the operator (GP models, operator_corrections.hpp): a ClassHypotheses on `labelled` names objects of
// a recent view and their right labels; the GP is updated with their descriptors, saved to `updated_model` (default
// MODEL.updated.gpm beside the model, never the model itself) and used for the next messages.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>

#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include "gpipm_learning/classifier_file.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/gp_classifier.hpp"
#include "gpipm_learning/model_file.hpp"
#include "gpipm_learning/open_set.hpp"
#include "gpipm_learning/svm_classifier.hpp"
#include "gpipm_learning/svm_model_file.hpp"
#include "operator_corrections.hpp"

namespace gpipm::learning {

namespace msg = gpipm_interfaces::msg;

namespace {

std::optional<GpClassifier> load_if_gp(const std::string& path) {
  if (model_file_kind(path) == ModelFileKind::kGpClassifier) return load_model(path);
  return std::nullopt;
}

}  // namespace

class ObjectClassifier : public gpipm::Node {
 public:
  explicit ObjectClassifier(const gpipm::NodeOptions& options)
      : Node("object_classifier", options),
        model_path_(declare_parameter<std::string>("model", "", "model file written by `gpipm learn train` (GP or SVM)")),
        gp_(load_if_gp(model_path_)) {
    if (!gp_) svm_.emplace(load_svm_model(model_path_));
    probability_.method = parse_probability_method(declare_parameter<std::string>(
        "probabilities", "mean", "GP models: mean (softmax of the latent mean, well calibrated) or monte_carlo"));
    probability_.samples = static_cast<int>(declare_parameter<int64_t>(
        "samples", 1000, "GP models: Monte Carlo samples over the latent posterior per object"));
    probability_.seed = static_cast<uint64_t>(declare_parameter<int64_t>("seed", 20160, "GP models: Monte Carlo seed"));
    if (probability_.samples < 1) throw std::invalid_argument("parameter samples must be at least 1");
    declare_open_set();
    pub_ = create_publisher<msg::ClassHypotheses>("hypotheses", gpipm::QoS::reliable(10));
    sub_ = create_subscription<msg::ObjectDescriptors>(
        "descriptors", gpipm::QoS::reliable(10), [this](const msg::ObjectDescriptors& m) { classify(m); });
    declare_corrections();
    if (gp_) {
      get_logger().info("model with %d classes, %d features, log a^2 = %.3f, log b = %.3f, probabilities: %s",
                        gp_->num_classes(), gp_->dimension(), gp_->theta().log_signal_variance,
                        gp_->theta().log_length_scale, probability_method_name(probability_.method));
    } else {
      get_logger().info("SVM model with %zu classes, %d features, C = %g, gamma = %g, %d support vectors",
                        svm_->class_names().size(), svm_->dimension(), svm_->report().c, svm_->report().gamma,
                        svm_->report().support_vectors);
      if (probability_.method != ProbabilityMethod::kSoftmaxMean) {
        get_logger().warn("parameter probabilities = %s is ignored: %s is an SVM model",
                          probability_method_name(probability_.method), model_path_.c_str());
      }
    }
  }
  ~ObjectClassifier() override { stop_callbacks(); }

 private:
  // The open set's parameters; a threshold from the calibration file wins over `unknown_threshold`.
  void declare_open_set() {
    OpenSetOptions o;
    OpenSetCalibration given;
    given.threshold = declare_parameter<double>(
        "unknown_threshold", 0.0, "GP models, open set: novelty above which an object is more likely unknown; 0: off");
    const auto calibration = declare_parameter<std::string>(
        "unknown_calibration", "", "GP models, open set: training CSV (with groups) to calibrate the threshold from");
    o.quantile = declare_parameter<double>("unknown_quantile", o.quantile,
                                           "open set: the threshold is this quantile of held-out known views' novelty");
    o.sharpness = declare_parameter<double>("unknown_sharpness", o.sharpness,
                                            "open set: how fast the unknown probability rises around the threshold");
    given.sharpness = o.sharpness;
    if (!(given.threshold >= 0.0)) throw std::invalid_argument("parameter unknown_threshold must be >= 0");
    if (given.threshold == 0.0 && calibration.empty()) return;
    if (!gp_) {
      get_logger().warn("the open-set parameters are ignored: %s is an SVM model (no latent variance)", model_path_.c_str());
      return;
    }
    if (calibration.empty()) {
      given.plan = "parameter unknown_threshold";
      open_set_ = given;
    } else {
      const Dataset known = read_csv_dataset(calibration);
      if (known.dimension() != gp_->dimension())
        throw std::invalid_argument("parameter unknown_calibration: " + calibration + " has " +
                                    std::to_string(known.dimension()) + " features, the model " + model_path_ + " " +
                                    std::to_string(gp_->dimension()));
      open_set_ = calibrate_open_set(known, *gp_, o);
    }
    get_logger().info("open set: novelty threshold %.4f (%s)", open_set_->threshold, open_set_->plan.c_str());
  }

  void declare_corrections() {
    const auto updated = declare_parameter<std::string>(
        "updated_model", "", "GP models: where the model updated by the operator's labels is saved; empty: MODEL.updated.gpm");
    if (!gp_) return;
    corrections_.emplace(model_path_, updated);
    labelled_sub_ = create_subscription<msg::ClassHypotheses>(
        "labelled", gpipm::QoS::reliable(10), [this](const msg::ClassHypotheses& m) { learn(m); });
  }

  void learn(const msg::ClassHypotheses& labels) {
    try {
      std::unique_lock<std::mutex> lock(model_mutex_);
      const GpClassifier current = *gp_;  // a copy: the update runs without blocking classify()
      lock.unlock();
      GpClassifier updated = corrections_->learn(current, labels);
      lock.lock();
      gp_ = std::move(updated);
      get_logger().info("learnt %zu labelled object(s) (%s...): the model has %zu views, saved to %s",
                        labels.hypotheses.size(), labels.hypotheses.empty() ? "" : labels.hypotheses[0].label.c_str(),
                        gp_->labels().size(), corrections_->updated_path().c_str());
    } catch (const std::exception& e) {
      get_logger().warn("labelled objects not learnt: %s", e.what());
    }
  }

  int dimension() const { return gp_ ? gp_->dimension() : svm_->dimension(); }
  const std::vector<std::string>& class_names() const { return gp_ ? gp_->class_names() : svm_->class_names(); }

  void classify(const msg::ObjectDescriptors& in) {
    const auto start = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(model_mutex_);
    if (corrections_) corrections_->remember(in);
    msg::ClassHypotheses out;
    out.header = in.header;
    out.timings = in.timings;
    if (!in.descriptors.empty()) {
      const int d = dimension();
      Eigen::MatrixXd x(static_cast<long>(in.descriptors.size()), d);
      for (size_t i = 0; i < in.descriptors.size(); ++i) {
        const auto& descriptor = in.descriptors[i];
        if (static_cast<int>(descriptor.values.size()) != d) {
          get_logger().warn("rejected descriptors: object %u has %zu values, the model expects %d", descriptor.object_id,
                            descriptor.values.size(), d);
          return;
        }
        for (int j = 0; j < d; ++j) {
          const float v = descriptor.values[static_cast<size_t>(j)];
          if (!std::isfinite(v)) {
            get_logger().warn("rejected descriptors: object %u has a non-finite value at %d", descriptor.object_id, j);
            return;
          }
          x(static_cast<long>(i), j) = v;
        }
      }
      if (gp_) {
        add_gp_hypotheses(in, x, out);
      } else {
        add_svm_hypotheses(in, x, out);
      }
    }
    msg::StageTiming t;
    t.stage = "classify";
    t.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    out.timings.push_back(t);
    pub_->publish(std::move(out));
  }

  void add_gp_hypotheses(const msg::ObjectDescriptors& in, const Eigen::MatrixXd& x, msg::ClassHypotheses& out) const {
    const Prediction p = gp_->predict(x, probability_);
    Eigen::VectorXd novelty;
    if (open_set_) novelty = novelty_scores(*gp_, p.latent);
    const Eigen::MatrixXd probabilities =
        open_set_ ? open_set_probabilities(p.probabilities, novelty, *open_set_) : p.probabilities;
    std::vector<std::string> names = gp_->class_names();
    if (open_set_) names.emplace_back(kUnknownClass);
    for (size_t i = 0; i < in.descriptors.size(); ++i) {
      const long r = static_cast<long>(i);
      msg::ClassHypothesis h;
      h.object_id = in.descriptors[i].object_id;
      h.class_names = names;
      for (int c = 0; c < gp_->num_classes(); ++c) {
        h.latent_mean.push_back(p.latent.mean(r, c));
        h.latent_variance.push_back(p.latent.covariance[i](c, c));
      }
      if (open_set_) {
        h.latent_mean.push_back(0.0);
        h.latent_variance.push_back(novelty(r));
      }
      Eigen::Index best = 0;
      h.confidence = probabilities.row(r).maxCoeff(&best);  // first of equal maxima, as GpClassifier::predict
      for (Eigen::Index c = 0; c < probabilities.cols(); ++c) h.probabilities.push_back(probabilities(r, c));
      h.label = names[static_cast<size_t>(best)];
      out.hypotheses.push_back(std::move(h));
    }
  }

  void add_svm_hypotheses(const msg::ObjectDescriptors& in, const Eigen::MatrixXd& x, msg::ClassHypotheses& out) const {
    const Eigen::MatrixXd p = svm_->predict_proba(x);
    for (size_t i = 0; i < in.descriptors.size(); ++i) {
      const long r = static_cast<long>(i);
      msg::ClassHypothesis h;
      h.object_id = in.descriptors[i].object_id;
      h.class_names = svm_->class_names();
      for (Eigen::Index c = 0; c < p.cols(); ++c) h.probabilities.push_back(p(r, c));
      Eigen::Index best = 0;
      h.confidence = p.row(r).maxCoeff(&best);  // first of equal maxima, as for the GP
      h.label = svm_->class_names()[static_cast<size_t>(best)];
      out.hypotheses.push_back(std::move(h));
    }
  }

  std::string model_path_;
  std::optional<GpClassifier> gp_;    // exactly one of gp_ and svm_ holds the model
  std::optional<SvmClassifier> svm_;
  ProbabilityOptions probability_;
  std::optional<OpenSetCalibration> open_set_;  // set: the hypotheses end in "unknown"
  std::shared_ptr<gpipm::Publisher<msg::ClassHypotheses>> pub_;
  std::shared_ptr<gpipm::Subscription<msg::ObjectDescriptors>> sub_;
  std::mutex model_mutex_;  // gp_ and corrections_ between classify() and learn()
  std::optional<OperatorCorrections> corrections_;  // GP models
  std::shared_ptr<gpipm::Subscription<msg::ClassHypotheses>> labelled_sub_;
};

}  // namespace gpipm::learning

GPIPM_REGISTER_COMPONENT_AS(gpipm_learning, ObjectClassifier, gpipm::learning::ObjectClassifier)
