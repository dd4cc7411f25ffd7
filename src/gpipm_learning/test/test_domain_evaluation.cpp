// Accuracy per domain (sim -> real, real -> real, mixed -> real) on small synthetic domains with a shift, and
// the folds of whole groups it relies on.
#include "test_support.hpp"

#include "gpipm_learning/domain_evaluation.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/grouped_folds.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

using namespace gpipm::learning;

namespace {

// Class c of `classes` around (4c + shift, 0), `per_group` rows per group, groups "<prefix>k" of one class each.
Dataset domain(const std::vector<std::string>& classes, int groups_per_class, int per_group, double shift,
               const std::string& source, std::uint64_t seed) {
  Dataset d;
  d.source = source;
  d.class_names = classes;
  d.feature_names = {"w0", "w1"};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  const int n = static_cast<int>(classes.size()) * groups_per_class * per_group;
  d.features.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const int group = i / per_group, c = group % static_cast<int>(classes.size());
    d.features(i, 0) = 4.0 * c + shift + noise(rng);
    d.features(i, 1) = noise(rng);
    d.labels.push_back(c);
    d.groups.push_back(source + "_scene" + std::to_string(group));
  }
  return d;
}

GpClassifierModel quick_gp() {
  FitOptions fit;
  fit.optimise = false;
  fit.theta = {3.0, 0.0};  // signal variance e^3: confident on these well separated clusters
  return GpClassifierModel(fit);
}

const DomainSetting& setting(const DomainEvaluation& e, const std::string& name) {
  for (const DomainSetting& s : e.settings)
    if (s.name == name) return s;
  throw std::runtime_error("no setting " + name);
}

}  // namespace

// The simulator's classes sit where the other real class is: sim -> real gets them wrong, the real folds right.
TEST(DomainEvaluation, RealToRealIsPerfectOnASeparableTargetAndSimToRealIsNot) {
  const std::vector<Domain> domains = align_domains(
      {{"sim", domain({"box", "can"}, 3, 6, 4.0, "sim.csv", 1)}, {"real", domain({"box", "can"}, 4, 5, 0.0, "real.csv", 2)}});
  GpClassifierModel gp = quick_gp();
  std::size_t fits = 0;
  const DomainEvaluation e = evaluate_domains(gp, domains, "real", grouped_fold_plan(domains[1].data),
                                              [&](const std::string&, std::size_t, std::size_t, double) { ++fits; });
  ASSERT_EQ(e.settings.size(), 3u);
  EXPECT_EQ(e.settings[0].name, "sim->real");
  EXPECT_EQ(fits, 1u + 8u + 8u);  // one sim fit, one per left-out scene for real->real and mixed->real
  for (const DomainSetting& s : e.settings) EXPECT_EQ(s.metrics.examples, 40u) << s.name;
  EXPECT_DOUBLE_EQ(setting(e, "real->real").metrics.accuracy, 1.0);
  EXPECT_LT(setting(e, "sim->real").metrics.accuracy, 0.6);
  const DomainSetting& sim = setting(e, "sim->real");
  EXPECT_LE(sim.accuracy_interval.low, sim.metrics.accuracy);
  EXPECT_GE(sim.accuracy_interval.high, sim.metrics.accuracy);
  const std::string text = format_domain_evaluation(e);
  EXPECT_NE(text.find("mixed->real"), std::string::npos) << text;
  EXPECT_NE(text.find("recall box"), std::string::npos) << text;
}

// A target class the simulator never made is counted (and noted), not an error; classes are the union.
TEST(DomainEvaluation, ATargetClassUnknownToSimIsReportedNotAnError) {
  const std::vector<Domain> domains = align_domains(
      {{"sim", domain({"box", "can"}, 3, 6, 0.0, "sim.csv", 1)}, {"real", domain({"box", "can", "mug"}, 3, 4, 0.0, "real.csv", 2)}});
  EXPECT_EQ(domains[0].data.class_names, (std::vector<std::string>{"box", "can", "mug"}));
  GpClassifierModel gp = quick_gp();
  const DomainEvaluation e = evaluate_domains(gp, domains, "real", grouped_k_fold_plan(domains[1].data, 3));
  const DomainSetting& sim = setting(e, "sim->real");
  EXPECT_DOUBLE_EQ(sim.metrics.true_positive_rate[2], 0.0);  // mug can never be right
  EXPECT_EQ(sim.metrics.confusion.col(2).sum(), 0);          // nor predicted
  ASSERT_EQ(sim.notes.size(), 1u);
  EXPECT_NE(sim.notes[0].find("mug"), std::string::npos) << sim.notes[0];
  EXPECT_DOUBLE_EQ(setting(e, "mixed->real").metrics.true_positive_rate[2], 1.0) << format_domain_evaluation(e);
}

// A target with one class: its own folds can only predict it (probability 1), without fitting a classifier.
TEST(DomainEvaluation, OneClassTrainingPartPredictsThatClass) {
  const std::vector<Domain> domains = align_domains(
      {{"sim", domain({"box", "can"}, 3, 6, 0.0, "sim.csv", 1)}, {"real", domain({"box"}, 4, 5, 0.0, "real.csv", 2)}});
  GpClassifierModel gp = quick_gp();
  const DomainEvaluation e = evaluate_domains(gp, domains, "real", grouped_fold_plan(domains[1].data));
  EXPECT_DOUBLE_EQ(setting(e, "real->real").metrics.accuracy, 1.0);
  EXPECT_GT(setting(e, "sim->real").metrics.accuracy, 0.9);
}

TEST(DomainEvaluation, GroupedKFoldsNeverSplitAGroupAndHoldEveryRowOnce) {
  // 105 rows in groups of 1, 2, ..., 14 rows.
  Dataset d = domain({"box"}, 1, 105, 0.0, "real.csv", 3);
  d.groups.clear();
  for (int k = 1, row = 0; row < 105; ++k)
    for (int j = 0; j < k && row < 105; ++j, ++row) d.groups.push_back("g" + std::to_string(k));
  const FoldPlan plan = grouped_k_fold_plan(d, 4);
  ASSERT_EQ(plan.size(), 4u);
  std::map<std::string, std::set<std::size_t>> folds_of_group;
  std::vector<int> seen(d.size(), 0);
  for (std::size_t f = 0; f < plan.size(); ++f)
    for (std::size_t r : plan.test_rows[f]) folds_of_group[d.groups[r]].insert(f), ++seen[r];
  for (const auto& [group, folds] : folds_of_group) EXPECT_EQ(folds.size(), 1u) << group << " is split";
  for (int s : seen) EXPECT_EQ(s, 1);
  for (const auto& rows : plan.test_rows) EXPECT_NEAR(static_cast<double>(rows.size()), 105.0 / 4, 8.0);
  // Fewer groups than folds: one fold per group.
  EXPECT_EQ(grouped_k_fold_plan(domain({"box", "can"}, 1, 3, 0.0, "r.csv", 1), 5).size(), 2u);
}

TEST(DomainEvaluation, ErrorsNameTheFiles) {
  Dataset wide = domain({"box", "can"}, 2, 3, 0.0, "real.csv", 2);
  wide.features.conservativeResize(Eigen::NoChange, 3);
  wide.features.col(2).setZero();
  wide.feature_names.push_back("w2");
  const Dataset sim = domain({"box", "can"}, 2, 3, 0.0, "sim.csv", 1);
  test::expect_data_error([&] { align_domains({{"sim", sim}, {"real", wide}}); }, "real.csv has 3 features, sim.csv has 2");
  Dataset renamed = domain({"box", "can"}, 2, 3, 0.0, "real.csv", 2);
  renamed.feature_names[1] = "x1";
  test::expect_data_error([&] { align_domains({{"sim", sim}, {"real", renamed}}); }, "sim.csv");
  test::expect_data_error([&] { align_domains({{"sim", sim}, {"real", renamed}}); }, "real.csv");
  test::expect_data_error([&] { align_domains({{"sim", sim}, {"sim", sim}}); }, "two domains");
  Dataset no_groups = sim;
  no_groups.groups.clear();
  test::expect_data_error([&] { grouped_k_fold_plan(no_groups, 3); }, "sim.csv");
  GpClassifierModel gp = quick_gp();
  const std::vector<Domain> aligned = align_domains({{"sim", sim}});
  test::expect_data_error([&] { evaluate_domains(gp, aligned, "real", grouped_fold_plan(sim)); }, "'real'");
}

TEST(DomainEvaluation, WilsonIntervalMatchesTheFormula) {
  const ProportionInterval none = wilson_interval(0, 10), all = wilson_interval(10, 10), half = wilson_interval(50, 100);
  EXPECT_NEAR(none.low, 0.0, 1e-12);
  EXPECT_NEAR(none.high, 0.2775, 1e-4);
  EXPECT_NEAR(all.low, 0.7225, 1e-4);
  EXPECT_NEAR(half.low, 0.4038, 1e-4);
  EXPECT_NEAR(half.high, 0.5962, 1e-4);
}
