// `gpipm learn train|predict|evaluate` as a user runs them, and the ObjectClassifier component in a container
// process classifying descriptors published by this process over DDS.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "process_helpers.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;
namespace msg = gpipm_interfaces::msg;
namespace fs = std::filesystem;

namespace {

// Three classes of 4-d points around well separated centres: what a descriptor file of three object
// categories looks like, small enough to train in well under a second.
const std::vector<std::string> kClasses = {"bowl", "can", "mug"};
std::vector<float> centre(size_t c) { return {float(c) * 3.0f, 1.0f - float(c), 2.0f * float(c % 2), 0.5f}; }

class LearningSystem : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gpipm_learning_system_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    std::ofstream csv(dir_ / "objects.csv");
    csv << "f0,f1,f2,f3,label\n";
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 0.6f);
    for (int i = 0; i < 90; ++i) {
      const size_t c = static_cast<size_t>(i % 3);
      for (float v : centre(c)) csv << v + noise(rng) << ",";
      csv << kClasses[c] << "\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  CommandResult learn(std::vector<std::string> args) {
    args.insert(args.begin(), {gpipm_exe(), "learn"});
    return run_command(args, 120s);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void train_model() {
    const auto r = learn({"train", path("objects.csv"), "-o", path("objects.gpm"), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }

  fs::path dir_;
};

bool is_png(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

TEST_F(LearningSystem, TrainPredictAndEvaluateFromTheCommandLine) {
  train_model();
  auto r = learn({"predict", path("objects.gpm"), path("objects.csv"), "-o", path("predictions.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const size_t at = r.output.find("accuracy: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_GE(std::stod(r.output.substr(at + 10)), 0.9) << r.output;
  std::ifstream predictions(path("predictions.csv"));
  std::string header;
  std::getline(predictions, header);
  EXPECT_EQ(header, "row,label,confidence,p_bowl,p_can,p_mug");

  // Cross-validation of the GP, with its pictures.
  fs::create_directories(dir_ / "plots");
  r = learn({"evaluate", path("objects.csv"), "--folds", "3", "--plots", path("plots"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "stratified 3-fold")) << r.output;
  EXPECT_TRUE(contains(r.output, "accuracy")) << r.output;
  EXPECT_TRUE(contains(r.output, "ECE")) << r.output;
  EXPECT_TRUE(is_png(path("plots/objects_gp_confusion.png")));
  EXPECT_TRUE(is_png(path("plots/objects_gp_reliability.png")));

  // The SVM baseline the same way, and a trained model on (here: its own) labelled data.
  r = learn({"evaluate", path("objects.csv"), "--classifier", "svm", "--folds", "3", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "SVM")) << r.output;
  r = learn({"evaluate", path("objects.gpm"), path("objects.csv"), "--plots", path("plots")});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(is_png(path("plots/objects_model_confusion.png")));
}

TEST_F(LearningSystem, CommandLineErrorsNameWhatIsWrong) {
  auto r = learn({"evaluate", path("objects.csv"), "--classifier", "knn"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "--classifier expects gp or svm, got 'knn'")) << r.output;
  r = learn({"evaluate", path("objects.csv"), "--folds", "40"});  // 30 examples per class
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "fold")) << r.output;
  std::ofstream(path("broken.gpm")) << "gpipm_learning GP model\nversion 1\nclasses 3\n";
  r = learn({"predict", path("broken.gpm"), path("objects.csv")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "broken.gpm")) << r.output;
  r = learn({"train", path("missing.csv"), "-o", path("x.gpm")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "missing.csv")) << r.output;
}

class ObjectClassifierSystem : public LearningSystem {
 protected:
  void SetUp() override {
    LearningSystem::SetUp();
    train_model();
    container_ = start_container("classifier_container");
    ASSERT_TRUE(container_);
  }
  void TearDown() override {
    if (container_) {
      EXPECT_EQ(container_->stop(SIGINT, 10s), 0) << container_->output();
    }
    LearningSystem::TearDown();
  }
  CommandResult load(const std::string& model, const std::string& probabilities = "mean") {
    return run_command({gpipm_exe(), "component", "load", "/classifier_container", "gpipm_learning",
                        "gpipm_learning::ObjectClassifier", "-p", "model:=" + model, "-p",
                        "probabilities:=" + probabilities, "-r", "descriptors:=/objects/descriptors", "-r",
                        "hypotheses:=/objects/hypotheses"},
                       30s);
  }
  std::unique_ptr<Background> container_;
};

msg::ObjectDescriptors descriptors_of(const std::vector<std::vector<float>>& rows, uint32_t first_id) {
  msg::ObjectDescriptors m;
  m.header.frame_id = "table";
  for (size_t i = 0; i < rows.size(); ++i) {
    msg::ObjectDescriptor d;
    d.object_id = first_id + static_cast<uint32_t>(i);
    d.values = rows[i];
    m.descriptors.push_back(d);
  }
  msg::StageTiming t;
  t.stage = "describe";
  t.milliseconds = 1.5;
  m.timings.push_back(t);
  return m;
}

TEST_F(ObjectClassifierSystem, ClassifiesDescriptorsPublishedByAnotherProcess) {
  const auto r = load(path("objects.gpm"));
  ASSERT_EQ(r.exit_code, 0) << r.output << container_->output();
  ASSERT_TRUE(container_->wait_for_text("model with 3 classes, 4 features", 10s)) << container_->output();

  NodeOptions o;
  o.publish_logs = false;
  Node n("classifier_test_peer", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::vector<msg::ClassHypotheses> got;
  auto sub = n.create_subscription<msg::ClassHypotheses>("/objects/hypotheses", QoS::reliable(10),
                                                         [&](const msg::ClassHypotheses& m) { got.push_back(m); });
  auto pub = n.create_publisher<msg::ObjectDescriptors>("/objects/descriptors", QoS::reliable(10));
  ASSERT_TRUE(pub->wait_for_subscriptions(1, 10s));
  // Hypotheses published before this subscription matches the component's publisher would be lost.
  ASSERT_TRUE(ex.spin_until([&] { return sub->remote_publisher_count() > 0; }, 10s));

  pub->publish(descriptors_of({centre(2), centre(0), centre(1)}, 10));
  ASSERT_TRUE(ex.spin_until([&] { return !got.empty(); }, 10s)) << container_->output();
  const msg::ClassHypotheses& h = got.front();
  EXPECT_EQ(h.header.frame_id, "table");
  ASSERT_EQ(h.hypotheses.size(), 3u);
  const std::vector<std::string> expected = {"mug", "bowl", "can"};
  for (size_t i = 0; i < 3; ++i) {
    const msg::ClassHypothesis& c = h.hypotheses[i];
    EXPECT_EQ(c.object_id, 10 + i);
    EXPECT_EQ(c.class_names, kClasses);
    EXPECT_EQ(c.label, expected[i]);
    ASSERT_EQ(c.probabilities.size(), 3u);
    double sum = 0;
    for (double p : c.probabilities) sum += p;
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(c.confidence, *std::max_element(c.probabilities.begin(), c.probabilities.end()));
    EXPECT_GT(c.confidence, 0.5);
    ASSERT_EQ(c.latent_variance.size(), 3u);
    for (double v : c.latent_variance) EXPECT_GT(v, 0.0);
  }
  ASSERT_EQ(h.timings.size(), 2u);  // the describer's, passed on, then the classifier's own
  EXPECT_EQ(h.timings[0].stage, "describe");
  EXPECT_EQ(h.timings[1].stage, "classify");

  // A point far from all training data: the GP says it does not know (confidence near 1/3), unlike a
  // point at a class centre.
  got.clear();
  pub->publish(descriptors_of({{40.0f, -40.0f, 40.0f, -40.0f}}, 20));
  ASSERT_TRUE(ex.spin_until([&] { return !got.empty(); }, 10s));
  EXPECT_LT(got.front().hypotheses.at(0).confidence, 0.45);

  // Descriptors of the wrong length are rejected with the reason logged; the component keeps working.
  got.clear();
  pub->publish(descriptors_of({{1.0f, 2.0f}}, 30));
  EXPECT_TRUE(container_->wait_for_text("object 30 has 2 values, the model expects 4", 10s)) << container_->output();
  pub->publish(descriptors_of({centre(1)}, 31));
  ASSERT_TRUE(ex.spin_until([&] { return !got.empty(); }, 10s));
  ASSERT_EQ(got.size(), 1u) << "the rejected message must not produce hypotheses";
  EXPECT_EQ(got.front().hypotheses.at(0).object_id, 31u);
  EXPECT_EQ(got.front().hypotheses.at(0).label, "can");
}

TEST_F(ObjectClassifierSystem, LoadingWithAMissingModelFailsWithTheFileNamed) {
  const auto r = load(path("nowhere.gpm"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "nowhere.gpm")) << r.output;
  // The container keeps serving: a bad method is refused by name, then a good load works.
  train_model();
  const auto bad = load(path("objects.gpm"), "median");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_TRUE(contains(bad.output, "'median'")) << bad.output;
  const auto ok = load(path("objects.gpm"), "monte_carlo");
  EXPECT_EQ(ok.exit_code, 0) << ok.output << container_->output();
  EXPECT_TRUE(container_->wait_for_text("probabilities: monte_carlo", 10s)) << container_->output();
}

}  // namespace
