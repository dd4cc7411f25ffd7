// The ObjectClassifier component loaded from its library as the container loads it, talking over DDS, serving a
// GP model file and an SVM model file.
#include <gtest/gtest.h>

#include <gpipm/component_loader.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>

#include "gpipm_learning/model_file.hpp"
#include "gpipm_learning/open_set.hpp"
#include "gpipm_learning/svm_model_file.hpp"
#include "test_support.hpp"

using namespace std::chrono_literals;
using namespace gpipm::learning;
namespace msg = gpipm_interfaces::msg;

namespace {

// Four objects with three descriptor values each (float, as the message carries them).
Eigen::MatrixXd objects() {
  const Eigen::MatrixXd x = test::random_clusters(4, 3, 3, 2.0, 61).features;
  return x.cast<float>().cast<double>();
}

msg::ClassHypotheses classify_over_dds(const std::string& model_path, const Eigen::MatrixXd& x = objects(),
                                       const std::vector<std::pair<std::string, gpipm::ParameterValue>>& more = {}) {
  gpipm::ComponentLibrary library(GPIPM_LEARNING_COMPONENTS_LIBRARY);
  gpipm::NodeOptions options;
  options.parameter("model", model_path);
  for (const auto& [name, value] : more) options.parameter(name, value);
  options.publish_logs = false;
  auto component = library.create("gpipm_learning::ObjectClassifier", options);
  gpipm::NodeOptions quiet;
  quiet.publish_logs = false;
  gpipm::Node probe("object_classifier_probe", "/", quiet);
  auto descriptors = probe.create_publisher<msg::ObjectDescriptors>("descriptors", gpipm::QoS::reliable(10));
  std::mutex mutex;
  std::optional<msg::ClassHypotheses> received;
  auto hypotheses = probe.create_subscription<msg::ClassHypotheses>(
      "hypotheses", gpipm::QoS::reliable(10), [&](const msg::ClassHypotheses& m) {
        std::lock_guard<std::mutex> lock(mutex);
        received = m;
      });
  msg::ObjectDescriptors in;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    msg::ObjectDescriptor d;
    d.object_id = static_cast<uint32_t>(10 + i);
    for (Eigen::Index j = 0; j < x.cols(); ++j) d.values.push_back(static_cast<float>(x(i, j)));
    in.descriptors.push_back(d);
  }
  gpipm::SingleThreadedExecutor executor;
  executor.add_node(*component);
  executor.add_node(probe);
  // Publish until the subscriptions have matched (nothing is latched).
  const bool arrived = executor.spin_until(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        if (received) return true;
        descriptors->publish(in);
        return false;
      },
      10s);
  EXPECT_TRUE(arrived) << "no hypotheses from the ObjectClassifier";
  std::lock_guard<std::mutex> lock(mutex);
  return received.value_or(msg::ClassHypotheses{});
}

TEST(ObjectClassifier, ServesAnSvmModelWithItsProbabilitiesAndNoLatentValues) {
  SvmOptions o;
  o.c_values = powers_of_two(-1, 5, 2);
  o.gamma_values = powers_of_two(-5, 1, 2);
  SvmClassifier svm(o);
  Dataset data = test::random_clusters(60, 3, 3, 2.0, 63);
  data.class_names = {"can", "mug", "bowl"};
  svm.fit(data);
  const std::string path = test::temp_path("component.svm");
  save_svm_model(svm, path);
  const msg::ClassHypotheses out = classify_over_dds(path);
  std::filesystem::remove(path);
  const Eigen::MatrixXd expected = svm.predict_proba(objects());
  ASSERT_EQ(out.hypotheses.size(), 4u);
  for (std::size_t i = 0; i < out.hypotheses.size(); ++i) {
    const msg::ClassHypothesis& h = out.hypotheses[i];
    EXPECT_EQ(h.object_id, 10u + i);
    EXPECT_EQ(h.class_names, data.class_names);
    ASSERT_EQ(h.probabilities.size(), 3u);
    Eigen::Index best = 0;
    const double confidence = expected.row(static_cast<Eigen::Index>(i)).maxCoeff(&best);
    for (Eigen::Index c = 0; c < 3; ++c) {
      EXPECT_EQ(h.probabilities[static_cast<std::size_t>(c)], expected(static_cast<Eigen::Index>(i), c));
    }
    EXPECT_TRUE(h.latent_mean.empty());
    EXPECT_TRUE(h.latent_variance.empty());
    EXPECT_EQ(h.label, data.class_names[static_cast<std::size_t>(best)]);
    EXPECT_EQ(h.confidence, confidence);
  }
  ASSERT_FALSE(out.timings.empty());
  EXPECT_EQ(out.timings.back().stage, "classify");
}

TEST(ObjectClassifier, ServesAGpModelWithLatentValues) {
  FitOptions o;
  o.optimise = false;
  o.theta = {1.5, 0.2};
  const GpClassifier gp = GpClassifier::fit(test::random_clusters(45, 3, 3, 2.0, 65), o);
  const std::string path = test::temp_path("component.gpm");
  save_model(gp, path);
  const msg::ClassHypotheses out = classify_over_dds(path);
  std::filesystem::remove(path);
  const Prediction expected = gp.predict(objects());
  ASSERT_EQ(out.hypotheses.size(), 4u);
  for (std::size_t i = 0; i < out.hypotheses.size(); ++i) {
    const msg::ClassHypothesis& h = out.hypotheses[i];
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    ASSERT_EQ(h.latent_mean.size(), 3u);
    ASSERT_EQ(h.latent_variance.size(), 3u);
    for (Eigen::Index c = 0; c < 3; ++c) {
      const std::size_t k = static_cast<std::size_t>(c);
      EXPECT_EQ(h.probabilities[k], expected.probabilities(r, c));
      EXPECT_EQ(h.latent_mean[k], expected.latent.mean(r, c));
      EXPECT_EQ(h.latent_variance[k], expected.latent.covariance[i](c, c));
    }
    EXPECT_EQ(h.label, gp.class_names()[static_cast<std::size_t>(expected.labels[i])]);
    EXPECT_EQ(h.confidence, expected.confidence(r));
  }
}

TEST(ObjectClassifier, RejectsAFileThatIsNoModel) {
  const std::string path = test::temp_path("component.txt");
  std::ofstream(path) << "label,x\n";
  gpipm::ComponentLibrary library(GPIPM_LEARNING_COMPONENTS_LIBRARY);
  gpipm::NodeOptions options;
  options.parameter("model", path);
  options.publish_logs = false;
  try {
    library.create("gpipm_learning::ObjectClassifier", options);
    FAIL() << "expected FileFormatError";
  } catch (const FileFormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1: not a gpipm_learning model file"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// Open set: an object far from every training cluster is "unknown"; the classes end in it.
TEST(ObjectClassifier, CallsAnObjectUnlikeEveryKnownClassUnknownWithAThreshold) {
  const Dataset train = test::random_clusters(45, 3, 3, 2.0, 65);
  const GpClassifier gp = GpClassifier::fit(train);
  const std::string path = test::temp_path("open_set.gpm");
  save_model(gp, path);
  Eigen::MatrixXd x(2, 3);
  x.row(0) = train.features.row(0);  // a training view (novelty about 0.4-0.7 here: the classes saturate)
  x.row(1) = Eigen::RowVector3d::Constant(60.0);
  const msg::ClassHypotheses out = classify_over_dds(path, x, {{"unknown_threshold", gpipm::ParameterValue(0.85)}});
  std::filesystem::remove(path);
  ASSERT_EQ(out.hypotheses.size(), 2u);
  for (const msg::ClassHypothesis& h : out.hypotheses) {
    ASSERT_EQ(h.class_names.size(), 4u);
    EXPECT_EQ(h.class_names.back(), kUnknownClass);
    ASSERT_EQ(h.probabilities.size(), 4u);
    ASSERT_EQ(h.latent_variance.size(), 4u);
    double sum = 0;
    for (double p : h.probabilities) sum += p;
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  EXPECT_EQ(out.hypotheses[0].label, train.class_names[static_cast<std::size_t>(train.labels[0])]);
  EXPECT_EQ(out.hypotheses[1].label, kUnknownClass);
  EXPECT_GT(out.hypotheses[1].latent_variance.back(), 0.9);  // its novelty
  EXPECT_GT(out.hypotheses[1].probabilities.back(), 0.5);
}

TEST(ObjectClassifier, RefusesACalibrationFileThatDoesNotFitTheModelNamingTheParameter) {
  const GpClassifier gp = GpClassifier::fit(test::random_clusters(45, 3, 3, 2.0, 65));
  const std::string model = test::temp_path("open_set_model.gpm"), csv = test::temp_path("open_set_known.csv");
  save_model(gp, model);
  test::write_text(csv, "a,b,label\n1,2,x\n3,4,y\n");
  gpipm::ComponentLibrary library(GPIPM_LEARNING_COMPONENTS_LIBRARY);
  gpipm::NodeOptions options;
  options.parameter("model", model).parameter("unknown_calibration", csv);
  options.publish_logs = false;
  try {
    library.create("gpipm_learning::ObjectClassifier", options);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("unknown_calibration"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(csv), std::string::npos) << e.what();
  }
  std::filesystem::remove(model);
  std::filesystem::remove(csv);
}

}  // namespace
