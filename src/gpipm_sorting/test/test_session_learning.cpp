// Learning from the operator in a session (session_learning.hpp, run_session with operator_corrects): the
// operator's word is kept for the object, the view goes into the GP, later cycles use the updated GP, and
// nothing the operator refuses ends in a wrong bin.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/svm_classifier.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/fpfh_features.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sorting/session_learning.hpp"
#include "gpipm_sorting/sorting_session.hpp"

using namespace gpipm::sorting;
namespace gl = gpipm::learning;

namespace {

constexpr int kWords = 8;

// 40 codes of two categories, the second shifted in every other word: a GP learns them, nothing more.
gl::Dataset small_data() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  gl::Dataset d;
  d.class_names = {"box", "can"};
  d.features.resize(40, kWords);
  for (int i = 0; i < 40; ++i) {
    for (int w = 0; w < kWords; ++w) d.features(i, w) = u(rng) + (i % 2) * (w % 2);
    d.labels.push_back(i % 2);
  }
  return d;
}

Recogniser recogniser_with(std::shared_ptr<const gl::Classifier> classifier) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Eigen::MatrixXf centres(kWords, gpipm::perception::kFpfhBins);
  for (Eigen::Index i = 0; i < centres.size(); ++i) centres(i) = u(rng);
  return Recogniser({}, {}, gpipm::perception::Codebook(centres), std::move(classifier));
}

std::shared_ptr<gl::GpClassifierModel> trained_gp() {
  auto gp = std::make_shared<gl::GpClassifierModel>();
  gp->fit(small_data());
  return gp;
}

// One view with two objects, on tracks 5 and 6; the second's code looks like a box.
Recognition view_of_two() {
  Recognition r;
  for (int k = 0; k < 2; ++k) {
    RecognisedObject o;
    o.probabilities = Eigen::Vector2d(0.5, 0.5);
    o.code = Eigen::VectorXd::Constant(kWords, 0.5);
    r.objects.push_back(o);
  }
  return r;
}

}  // namespace

TEST(SessionLearning, TheOperatorRefusesOnlyAWrongBinOfAKnownCategory) {
  const Recogniser base = recogniser_with(trained_gp());
  const SessionLearning on(base, {"box", "can"}, true), off(base, {"box", "can"}, false);
  EXPECT_TRUE(on.refuses("box", "can"));
  EXPECT_FALSE(on.refuses("can", "can"));
  EXPECT_FALSE(on.refuses("box", "teapot"));  // no bin to name: nothing to correct
  EXPECT_FALSE(off.refuses("box", "can"));
}

TEST(SessionLearning, ACorrectionUpdatesTheGpAndTheNextCyclesUseIt) {
  const auto gp = trained_gp();
  const Recogniser base = recogniser_with(gp);
  SessionLearning learning(base, {"box", "can"}, true);
  const Recognition view = view_of_two();
  const Eigen::MatrixXd code = view.objects[1].code.transpose();
  const double before = gp->predict_proba(code)(0, 1);
  for (int i = 0; i < 3; ++i) {
    const std::string learnt = learning.correct(6, "can", view, {5, 6});
    EXPECT_NE(learnt.find("learnt"), std::string::npos) << learnt;
  }
  EXPECT_EQ(learning.corrections(), 3);
  EXPECT_EQ(learning.views_learnt(), 3);
  ASSERT_NE(learning.recogniser().classifier(), base.classifier());
  const auto* updated = dynamic_cast<const gl::GpClassifierModel*>(learning.recogniser().classifier().get());
  ASSERT_NE(updated, nullptr);
  EXPECT_EQ(updated->model().labels().size(), 43u);
  EXPECT_EQ(updated->model().theta().vector(), gp->model().theta().vector());
  EXPECT_GT(updated->predict_proba(code)(0, 1), before);
  EXPECT_EQ(gp->model().labels().size(), 40u);  // the session's own model is left as it was
  // The operator's word for that object beats the fused belief.
  TrackView v;
  v.track_id = 6;
  v.belief = Eigen::Vector2d(0.9, 0.1);
  learning.apply(v);
  EXPECT_EQ(v.label(), 1);
  EXPECT_TRUE(learning.told(6));
  EXPECT_FALSE(learning.told(5));
}

TEST(SessionLearning, WhatCannotBeLearntIsSaidAndTheWordIsStillKept) {
  auto svm = std::make_shared<gl::SvmClassifier>();
  svm->fit(small_data());
  const Recogniser with_svm = recogniser_with(svm);
  SessionLearning learning(with_svm, {"box", "can"}, true);
  EXPECT_NE(learning.correct(6, "can", view_of_two(), {5, 6}).find("nothing learnt"), std::string::npos);
  const Recogniser with_gp = recogniser_with(trained_gp());
  SessionLearning unseen(with_gp, {"box", "can"}, true);
  EXPECT_NE(unseen.correct(9, "can", view_of_two(), {5, 6}).find("not in this cycle's view"), std::string::npos);
  EXPECT_EQ(learning.views_learnt() + unseen.views_learnt(), 0);
  EXPECT_TRUE(learning.told(6));
  EXPECT_TRUE(unseen.told(9));
}

TEST(SessionLearning, ASessionWithACorrectingOperatorPutsNothingInAWrongBin) {
  const Recogniser recogniser = recogniser_with(trained_gp());
  const gpipm::sim::World world = gpipm::sim::generate_world(3, 6, {{"box", 1.0}, {"can", 1.0}});
  SessionOptions options;
  options.max_cycles = 25;
  options.operator_corrects = true;
  auto greedy = make_policy("greedy");
  const SessionResult r = run_session(world, recogniser, std::move(greedy), {"box", "can"}, options);
  EXPECT_EQ(r.wrong, 0u);
  int refused = 0;
  for (const CycleRecord& c : r.cycles) {
    if (c.corrected_to.empty()) continue;
    ++refused;
    EXPECT_FALSE(c.executed);
    EXPECT_EQ(c.corrected_to, c.true_category);
    EXPECT_FALSE(c.learnt.empty());
  }
  EXPECT_EQ(r.corrections, refused);
  EXPECT_GT(refused, 0) << "a GP of random codes should make mistakes here";
  // The same world without corrections: the robot's own mistakes are executed.
  options.operator_corrects = false;
  auto again = make_policy("greedy");
  const SessionResult plain = run_session(world, recogniser, std::move(again), {"box", "can"}, options);
  EXPECT_EQ(plain.corrections, 0);
  EXPECT_GT(plain.wrong, 0u);
}

TEST(SessionLearning, AfterAnUpdateATrackIsJudgedByTheUpdatedModelsViews) {
  const Recogniser base = recogniser_with(trained_gp());
  SessionLearning learning(base, {"box", "can"}, true);
  Recognition view = view_of_two();
  view.objects[0].probabilities = Eigen::Vector2d(0.2, 0.8);
  TrackView stale;
  stale.track_id = 5;
  stale.belief = Eigen::Vector2d(0.9, 0.1);  // the scene model's fusion of the old model's views
  learning.observe(view, {5, 6});            // before any update: the scene model's belief stands
  TrackView v = stale;
  learning.apply(v);
  EXPECT_EQ(v.belief, stale.belief);
  learning.correct(6, "can", view, {5, 6});
  v = stale;
  learning.apply(v);
  EXPECT_EQ(v.belief, stale.belief);  // no view of the new model yet
  learning.observe(view, {5, 6});
  v = stale;
  learning.apply(v);
  EXPECT_EQ(v.label(), 1);
  EXPECT_NEAR(v.belief(1), 0.8, 1e-12);
}

TEST(SessionLearning, TracksFollowTheObjectsTheObservationKept) {
  const Recognition view = view_of_two();
  // The first recognised object had no finite point: the observation holds only the second, on track 4.
  EXPECT_EQ(tracks_of_recognised(view, {1}, {4}), (std::vector<int>{0, 4}));
  EXPECT_EQ(tracks_of_recognised(view, {0, 1}, {7, 0}), (std::vector<int>{7, 0}));
}
