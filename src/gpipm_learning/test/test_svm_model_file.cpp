#include "test_support.hpp"

#include "gpipm_learning/classifier_file.hpp"
#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/model_file.hpp"
#include "gpipm_learning/svm_model_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace gpipm::learning;

namespace {

#define REQUIRE_FILE(var, name)                                                                        \
  const std::string var = test::classification_file(name);                                             \
  if (var.empty()) GTEST_SKIP() << name << " not found under " << test::data_dir() << " (set GPIPM_DATA)"

// The text with the line starting with `key ` replaced by `replacement` (which must exist once).
std::string replace_line(const std::string& text, const std::string& key, const std::string& replacement) {
  const std::size_t start = text.find("\n" + key + " ");
  EXPECT_NE(start, std::string::npos) << key;
  const std::size_t end = text.find('\n', start + 1);
  return text.substr(0, start + 1) + replacement + text.substr(end);
}

// A small SVM with four classes, a constant feature and a short grid, so it trains in well under a second.
SvmClassifier small_svm() {
  Dataset data = test::random_clusters(60, 3, 4, 2.0, 41);
  data.class_names = {"mug", "juice bottle", "can", "bowl"};
  data.features.col(1).setConstant(-3.0);
  SvmOptions options;
  options.c_values = powers_of_two(-1, 5, 2);
  options.gamma_values = powers_of_two(-5, 1, 2);
  SvmClassifier svm(options);
  svm.fit(data);
  return svm;
}

GpClassifier small_gp() {
  const Dataset data = test::random_clusters(30, 2, 3, 2.0, 43);
  FitOptions options;
  options.optimise = false;
  options.theta = {1.0, 0.3};
  return GpClassifier::fit(data, options);
}

template <typename Load>
void expect_format_error(Load&& load, const std::string& path, const std::string& fragment) {
  try {
    load(path);
    FAIL() << "expected FileFormatError containing '" << fragment << "'";
  } catch (const FileFormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

void expect_svm_load_error(const std::string& path, const std::string& fragment) {
  expect_format_error([](const std::string& p) { load_svm_model(p); }, path, fragment);
}

TEST(SvmModelFile, IrisRoundTripReproducesProbabilitiesExactly) {
  REQUIRE_FILE(iris, "iris.csv");
  const Dataset data = read_csv_dataset(iris);
  SvmClassifier svm;  // the full default grid search
  svm.fit(data);
  const std::string path = test::temp_path("iris.svm");
  save_svm_model(svm, path);
  const SvmClassifier loaded = load_svm_model(path);
  EXPECT_TRUE(loaded.fitted());
  EXPECT_EQ(loaded.class_names(), svm.class_names());
  EXPECT_EQ(loaded.dimension(), 4);
  EXPECT_EQ(loaded.report().c, svm.report().c);
  EXPECT_EQ(loaded.report().gamma, svm.report().gamma);
  EXPECT_EQ(loaded.report().inner_accuracy, svm.report().inner_accuracy);
  EXPECT_EQ(loaded.report().support_vectors, svm.report().support_vectors);
  const SvmModelParts a = svm.parts(), b = loaded.parts();
  EXPECT_EQ(a.platt_a, b.platt_a);  // Platt scaling survives bit for bit
  EXPECT_EQ(a.platt_b, b.platt_b);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.support_vectors, b.support_vectors);
  EXPECT_EQ(a.dual_coefficients, b.dual_coefficients);
  // Training points and points between the classes, where the probabilities are far from 0 and 1.
  Eigen::MatrixXd points(data.features.rows() + 20, 4);
  points.topRows(data.features.rows()) = data.features;
  for (int i = 0; i < 20; ++i)
    points.row(data.features.rows() + i) = 0.5 * (data.features.row(i) + data.features.row(149 - i));
  const Eigen::MatrixXd before = svm.predict_proba(points), after = loaded.predict_proba(points);
  EXPECT_EQ(before, after);
  EXPECT_LT(before.maxCoeff(), 1.0);
  EXPECT_GT(before.minCoeff(), 0.0);
  std::filesystem::remove(path);
}

TEST(SvmModelFile, RoundTripKeepsClassNamesStandardiserAndProbabilities) {
  const SvmClassifier svm = small_svm();
  const std::string path = test::temp_path("small.svm");
  save_svm_model(svm, path);
  const SvmClassifier loaded = load_svm_model(path);
  EXPECT_EQ(loaded.class_names(), (std::vector<std::string>{"mug", "juice bottle", "can", "bowl"}));
  EXPECT_EQ(loaded.parts().standardizer.constant_features(), std::vector<int>{1});
  EXPECT_EQ(loaded.parts().libsvm_classes, svm.parts().libsvm_classes);
  const Eigen::MatrixXd points = test::random_clusters(40, 3, 4, 2.0, 99).features;
  EXPECT_EQ(loaded.predict_proba(points), svm.predict_proba(points));
  EXPECT_NE(loaded.fit_summary().find("C = 2^"), std::string::npos) << loaded.fit_summary();
  // Saving the loaded model again writes the same file.
  const std::string again = test::temp_path("small_again.svm");
  save_svm_model(loaded, again);
  EXPECT_EQ(test::read_text(again), test::read_text(path));
  std::filesystem::remove(path);
  std::filesystem::remove(again);
}

TEST(SvmModelFile, RejectsOtherVersionsTruncationAndCorruption) {
  const std::string path = test::temp_path("bad.svm");
  save_svm_model(small_svm(), path);
  const std::string good = test::read_text(path);

  test::write_text(path, replace_line(good, "format_version", "format_version 2"));
  expect_svm_load_error(path, ":2: model format version 2 is not supported (this library reads version 1)");

  test::write_text(path, good.substr(0, good.size() / 2));
  expect_svm_load_error(path, "");

  test::write_text(path, good.substr(0, good.rfind("end\n")));
  expect_svm_load_error(path, "file ends early (truncated?), expected 'end'");

  test::write_text(path, good.substr(0, good.find("\nsupport_vectors ") + 1));
  expect_svm_load_error(path, "truncated");

  test::write_text(path, replace_line(good, "gamma", "gamma 0.5x"));
  expect_svm_load_error(path, ":6: 'gamma': value '0.5x' is not a finite number");

  test::write_text(path, replace_line(good, "prob_a", "prob_a 1 2"));
  expect_svm_load_error(path, "'prob_a': expected 6 values, found 2");

  test::write_text(path, replace_line(good, "libsvm_classes", "libsvm_classes 0 1 1 2"));
  expect_svm_load_error(path, "model contents are inconsistent: SvmClassifier: inconsistent model parts: libsvm class 1");

  test::write_text(path, replace_line(good, "support_vector_counts", "support_vector_counts 1 1 1 1"));
  // The total is bounded by the per-class counts before anything is allocated for it.
  expect_svm_load_error(path, "'support_vectors': '50' is not an integer in [1, 4]");

  test::write_text(path, replace_line(good, "kernel", "kernel linear"));
  expect_svm_load_error(path, ":4: unknown kernel 'linear'");

  test::write_text(path, "not a model\n");
  expect_svm_load_error(path, ":1: not a gpipm_learning model file (first line 'not a model')");

  test::write_text(path, "");
  expect_svm_load_error(path, "truncated");

  std::filesystem::remove(path);
  expect_svm_load_error(path, "cannot open model file");
}

TEST(SvmModelFile, EachLoaderRejectsTheOtherKind) {
  const std::string gp_path = test::temp_path("kind.gpm"), svm_path = test::temp_path("kind.svm");
  save_model(small_gp(), gp_path);
  save_svm_model(small_svm(), svm_path);
  expect_svm_load_error(gp_path, ":1: holds a gp_classifier model, not a svm_classifier one");
  expect_format_error([](const std::string& p) { load_model(p); }, svm_path,
                      ":1: holds a svm_classifier model, not a gp_classifier one");
  std::filesystem::remove(gp_path);
  std::filesystem::remove(svm_path);
}

TEST(SvmModelFile, SavingAnUntrainedModelThrows) {
  const SvmClassifier untrained;
  EXPECT_TRUE(untrained.class_names().empty());
  EXPECT_EQ(untrained.dimension(), 0);
  EXPECT_THROW(save_svm_model(untrained, test::temp_path("untrained.svm")), LearningError);
  EXPECT_FALSE(std::filesystem::exists(test::temp_path("untrained.svm")));
}

TEST(SvmModelFile, GridProgressSeesEveryPoint) {
  const Dataset data = test::random_clusters(40, 2, 2, 3.0, 45);
  SvmOptions options;
  options.c_values = {1.0, 4.0, 16.0};
  options.gamma_values = {0.25, 1.0};
  SvmClassifier svm(options);
  std::vector<std::size_t> done;
  svm.fit(data, [&](const SvmGridScore& score, std::size_t n, std::size_t total) {
    EXPECT_EQ(total, 6u);
    EXPECT_GT(score.c, 0.0);
    done.push_back(n);
  });
  EXPECT_EQ(done, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(svm.report().grid.size(), 6u);
}

TEST(ClassifierFile, LoadClassifierPicksTheRightKind) {
  const std::string gp_path = test::temp_path("any.gpm"), svm_path = test::temp_path("any.svm");
  const GpClassifier gp = small_gp();
  const SvmClassifier svm = small_svm();
  save_model(gp, gp_path);
  save_svm_model(svm, svm_path);
  EXPECT_EQ(model_file_kind(gp_path), ModelFileKind::kGpClassifier);
  EXPECT_EQ(model_file_kind(svm_path), ModelFileKind::kSvmClassifier);

  ProbabilityOptions monte_carlo;
  monte_carlo.method = ProbabilityMethod::kMonteCarlo;
  monte_carlo.samples = 200;
  const std::shared_ptr<Classifier> as_gp = load_classifier(gp_path, monte_carlo);
  ASSERT_NE(dynamic_cast<const GpClassifierModel*>(as_gp.get()), nullptr) << as_gp->name();
  EXPECT_TRUE(as_gp->fitted());
  EXPECT_EQ(as_gp->class_names(), gp.class_names());
  const Eigen::MatrixXd gp_points = test::random_clusters(10, 2, 3, 2.0, 47).features;
  EXPECT_EQ(as_gp->predict_proba(gp_points), gp.predict(gp_points, monte_carlo).probabilities);

  const std::shared_ptr<Classifier> as_svm = load_classifier(svm_path);
  ASSERT_NE(dynamic_cast<const SvmClassifier*>(as_svm.get()), nullptr) << as_svm->name();
  EXPECT_EQ(as_svm->class_names(), svm.class_names());
  const Eigen::MatrixXd svm_points = test::random_clusters(10, 3, 4, 2.0, 49).features;
  EXPECT_EQ(as_svm->predict_proba(svm_points), svm.predict_proba(svm_points));

  const std::string other = test::temp_path("any.txt");
  test::write_text(other, "gpipm_learning forest_classifier\nformat_version 1\n");
  expect_format_error([](const std::string& p) { load_classifier(p); }, other, ":1: unknown model kind 'forest_classifier'");
  test::write_text(other, "label,x\n");
  expect_format_error([](const std::string& p) { load_classifier(p); }, other, ":1: not a gpipm_learning model file");
  std::filesystem::remove(other);
  expect_format_error([](const std::string& p) { load_classifier(p); }, other, "cannot open model file");
  std::filesystem::remove(gp_path);
  std::filesystem::remove(svm_path);
}

TEST(ClassifierFile, ClassNamesThroughTheInterface) {
  GpClassifierModel gp;
  EXPECT_TRUE(static_cast<const Classifier&>(gp).class_names().empty());
  const Dataset data = test::random_clusters(30, 2, 3, 2.0, 51);
  FitOptions options;
  options.optimise = false;
  GpClassifierModel fitted(options);
  fitted.fit(data);
  EXPECT_EQ(static_cast<const Classifier&>(fitted).class_names(), data.class_names);
}

TEST(ClassifierFile, LabelsInModelOrderFollowsClassNames) {
  Dataset data;
  data.class_names = {"can", "mug"};
  data.labels = {0, 1, 1};
  data.source = "held_out.csv";
  EXPECT_EQ(labels_in_model_order(data, {"mug", "can"}), (std::vector<int>{1, 0, 0}));
  test::expect_data_error([&] { labels_in_model_order(data, {"mug", "bowl"}); },
                          "held_out.csv: example 0 has class 'can', which the model was not trained on");
}

}  // namespace
