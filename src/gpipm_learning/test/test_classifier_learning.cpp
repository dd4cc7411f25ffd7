// The ObjectClassifier component learning from the operator over DDS: a label on `labelled` for an object of a
// view it classified updates the GP, the updated model is saved beside the original (which stays as it was), and
// the next hypotheses come from the updated model. And the updated model may never be the original file.
#include <gtest/gtest.h>

#include <gpipm/component_loader.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>

#include <filesystem>
#include <mutex>
#include <optional>
#include <vector>

#include "gpipm_learning/model_file.hpp"
#include "test_support.hpp"

using namespace std::chrono_literals;
using namespace gpipm::learning;
namespace msg = gpipm_interfaces::msg;
namespace fs = std::filesystem;

namespace {

// One object far from the training clusters: the model is unsure of it until told.
msg::ObjectDescriptors view_of_a_stranger() {
  msg::ObjectDescriptors v;
  v.header.stamp.sec = 42;
  v.header.stamp.nanosec = 7;
  msg::ObjectDescriptor d;
  d.object_id = 3;
  d.values = {6.0f, -6.0f, 6.0f};
  v.descriptors.push_back(d);
  return v;
}

struct Probe {
  explicit Probe(gpipm::Node& component) : node("classifier_learning_probe", "/", quiet()) {
    descriptors = node.create_publisher<msg::ObjectDescriptors>("descriptors", gpipm::QoS::reliable(10));
    labelled = node.create_publisher<msg::ClassHypotheses>("labelled", gpipm::QoS::reliable(10));
    hypotheses = node.create_subscription<msg::ClassHypotheses>("hypotheses", gpipm::QoS::reliable(10),
                                                                [this](const msg::ClassHypotheses& m) {
                                                                  std::lock_guard<std::mutex> lock(mutex);
                                                                  received.push_back(m);
                                                                });
    executor.add_node(component);
    executor.add_node(node);
  }
  static gpipm::NodeOptions quiet() {
    gpipm::NodeOptions o;
    o.publish_logs = false;
    return o;
  }
  // Publishes the view until its hypotheses come back; returns them.
  std::optional<msg::ClassHypotheses> classify(const msg::ObjectDescriptors& view) {
    std::size_t before = count();
    const bool ok = executor.spin_until(
        [&] {
          if (count() > before) return true;
          descriptors->publish(view);
          return false;
        },
        10s);
    if (!ok) return std::nullopt;
    std::lock_guard<std::mutex> lock(mutex);
    return received.back();
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(mutex);
    return received.size();
  }
  gpipm::Node node;
  gpipm::SingleThreadedExecutor executor;
  std::shared_ptr<gpipm::Publisher<msg::ObjectDescriptors>> descriptors;
  std::shared_ptr<gpipm::Publisher<msg::ClassHypotheses>> labelled;
  std::shared_ptr<gpipm::Subscription<msg::ClassHypotheses>> hypotheses;
  std::mutex mutex;
  std::vector<msg::ClassHypotheses> received;
};

}  // namespace

TEST(ClassifierLearning, ALabelledObjectUpdatesTheModelSavedBesideTheOriginal) {
  FitOptions o;
  o.optimise = false;
  o.theta = {1.5, 0.2};
  const GpClassifier gp = GpClassifier::fit(test::random_clusters(45, 3, 3, 2.0, 65), o);
  const std::string dir = test::temp_path("learning");
  fs::create_directories(dir);
  const std::string path = dir + "/objects.gpm", updated = dir + "/objects.updated.gpm";
  save_model(gp, path);
  const std::string original = test::read_text(path);
  gpipm::ComponentLibrary library(GPIPM_LEARNING_COMPONENTS_LIBRARY);
  gpipm::NodeOptions options = Probe::quiet();
  options.parameter("model", path);
  auto component = library.create("gpipm_learning::ObjectClassifier", options);
  Probe probe(*component);
  const msg::ObjectDescriptors view = view_of_a_stranger();
  const auto first = probe.classify(view);
  ASSERT_TRUE(first.has_value()) << "no hypotheses from the ObjectClassifier";
  const std::string label = gp.class_names()[2];
  const double before = first->hypotheses.at(0).probabilities.at(2);

  msg::ClassHypotheses labels;
  labels.header = view.header;
  msg::ClassHypothesis h;
  h.object_id = 3;
  h.label = label;
  labels.hypotheses.push_back(h);
  ASSERT_TRUE(probe.labelled->wait_for_subscriptions(1, 10s));
  for (int i = 1; i <= 3; ++i) {  // three corrections of the same view, one at a time
    probe.labelled->publish(labels);
    const std::size_t views = 45 + static_cast<std::size_t>(i);
    ASSERT_TRUE(probe.executor.spin_until(
        [&] {
          try {
            return fs::exists(updated) && load_model(updated).labels().size() == views;
          } catch (const LearningError&) {
            return false;  // not there yet
          }
        },
        10s))
        << "no updated model of " << views << " views at " << updated;
  }
  EXPECT_EQ(test::read_text(path), original) << "the original model was changed";
  const GpClassifier saved = load_model(updated);
  EXPECT_EQ(saved.theta().vector(), gp.theta().vector());
  const auto after = probe.classify(view);
  ASSERT_TRUE(after.has_value());
  EXPECT_GT(after->hypotheses.at(0).probabilities.at(2), before);
  EXPECT_EQ(after->hypotheses.at(0).label, label);
  fs::remove_all(dir);
}

TEST(ClassifierLearning, TheUpdatedModelMayNotBeTheOriginal) {
  const GpClassifier gp = GpClassifier::fit(test::random_clusters(30, 3, 3, 2.0, 65));
  const std::string path = test::temp_path("same.gpm");
  save_model(gp, path);
  gpipm::ComponentLibrary library(GPIPM_LEARNING_COMPONENTS_LIBRARY);
  gpipm::NodeOptions options = Probe::quiet();
  options.parameter("model", path);
  options.parameter("updated_model", path);
  try {
    library.create("gpipm_learning::ObjectClassifier", options);
    FAIL() << "an updated_model equal to the model was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("updated_model"), std::string::npos) << e.what();
  }
  fs::remove(path);
}
