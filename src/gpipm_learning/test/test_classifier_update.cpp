// The operator's update of a trained GP (classifier_update.hpp): the same model as a fit with theta fixed on
// the union, found with fewer Newton iterations, and a clear refusal of what it cannot take.
#include "test_support.hpp"

#include "gpipm_learning/classifier_update.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/gp_classifier.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numeric>
#include <string>
#include <vector>

using namespace gpipm::learning;

namespace {

const RbfHyperparameters kTheta{1.2, 0.4};

FitOptions fixed_theta(bool standardize) {
  FitOptions o;
  o.optimise = false;
  o.theta = kTheta;
  o.standardize = standardize;
  return o;
}

std::vector<std::size_t> range(std::size_t from, std::size_t to) {
  std::vector<std::size_t> r(to - from);
  std::iota(r.begin(), r.end(), from);
  return r;
}

std::vector<std::string> names_of(const Dataset& d) {
  std::vector<std::string> out;
  for (int l : d.labels) out.push_back(d.class_names[static_cast<std::size_t>(l)]);
  return out;
}

struct Split {
  Dataset base, added, test;
};

Split split_clusters() {
  const Dataset all = test::random_clusters(90, 4, 3, 1.5, 17);
  return {all.subset(range(0, 60)), all.subset(range(60, 72)), all.subset(range(72, 90))};
}

}  // namespace

TEST(ClassifierUpdate, EqualsAFixedThetaFitOnTheUnion) {
  const Split s = split_clusters();
  const GpClassifier base = GpClassifier::fit(s.base, fixed_theta(true));
  const GpClassifier updated = update_classifier(base, s.added.features, names_of(s.added));
  // The reference: the union in the old model's standardised coordinates, fitted from scratch.
  Dataset union_set = s.base;
  union_set.features.conservativeResize(72, Eigen::NoChange);
  union_set.features.bottomRows(12) = s.added.features;
  union_set.labels.insert(union_set.labels.end(), s.added.labels.begin(), s.added.labels.end());
  union_set.groups.clear();
  Dataset standardised = union_set;
  standardised.features = base.standardizer().transform(union_set.features);
  const GpClassifier fresh = GpClassifier::fit(standardised, fixed_theta(false));
  ASSERT_EQ(updated.standardized_inputs().rows(), 72);
  const Prediction a = updated.predict(s.test.features);
  const Prediction b = fresh.predict(base.standardizer().transform(s.test.features));
  EXPECT_LT((a.probabilities - b.probabilities).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((a.latent.mean - b.latent.mean).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((updated.latent_mode() - fresh.latent_mode()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(updated.report().log_marginal_likelihood, fresh.report().log_marginal_likelihood, 1e-6);
  EXPECT_EQ(updated.theta().vector(), base.theta().vector());
}

TEST(ClassifierUpdate, WarmStartNeedsFewerNewtonIterationsThanACold) {
  const Split s = split_clusters();
  const GpClassifier base = GpClassifier::fit(s.base, fixed_theta(false));
  UpdateReport report;
  const GpClassifier updated = update_classifier(base, s.added.features, names_of(s.added), {}, &report);
  Dataset union_set = s.base;
  union_set.features = updated.standardized_inputs();
  union_set.labels = updated.labels();
  union_set.groups.clear();
  const GpClassifier cold = GpClassifier::fit(union_set, fixed_theta(false));
  EXPECT_EQ(report.added, 12);
  EXPECT_GT(report.newton_iterations, 0);
  EXPECT_LT(report.newton_iterations, cold.report().newton_iterations);
  EXPECT_EQ(updated.report().newton_iterations, report.newton_iterations);
}

TEST(ClassifierUpdate, LaterPredictionsFollowTheCorrection) {
  // Far from every training example the model says little; three corrections there teach it the class.
  const Split s = split_clusters();
  const GpClassifier base = GpClassifier::fit(s.base, fixed_theta(true));
  Eigen::MatrixXd there = base.standardizer().transform(s.base.features).colwise().mean();
  there.array() += 2.0;
  Eigen::MatrixXd raw = (there.array() * base.standardizer().scale().transpose().array()).matrix() +
                        base.standardizer().mean().transpose();
  const Eigen::MatrixXd three = raw.replicate(3, 1);
  const std::string wanted = base.class_names()[2];
  const GpClassifier updated = update_classifier(base, three, {wanted, wanted, wanted});
  EXPECT_EQ(updated.predict(raw).labels[0], 2);
  EXPECT_GT(updated.predict(raw).confidence(0), base.predict(raw).probabilities(0, 2));
}

TEST(ClassifierUpdate, RefusesWhatItCannotTake) {
  const Split s = split_clusters();
  const GpClassifier base = GpClassifier::fit(s.base, fixed_theta(true));
  const Eigen::MatrixXd one = s.added.features.topRows(1);
  const std::string known = base.class_names()[0];
  test::expect_data_error([&] { update_classifier(base, one, {"teapot"}); }, "teapot");
  test::expect_data_error([&] { update_classifier(base, one, {known, known}); }, "labels");
  test::expect_data_error([&] { update_classifier(base, Eigen::MatrixXd::Zero(1, 3), {known}); }, "features");
  Eigen::MatrixXd bad = s.added.features.topRows(2);
  bad(1, 0) = std::numeric_limits<double>::quiet_NaN();
  test::expect_data_error([&] { update_classifier(base, bad, {known, known}); }, "example 1");
  EXPECT_EQ(base.standardized_inputs().rows(), 60);  // the original is untouched
}
