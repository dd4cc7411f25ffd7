#include "test_support.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/model_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace gpipm::learning;

namespace {

GpClassifier trained() {
  Dataset data = test::random_clusters(40, 3, 4, 1.5, 31);
  data.class_names = {"mug", "juice bottle", "can", "bowl"};
  data.features.col(2).setConstant(7.0);  // a constant feature, to carry its standardiser flag through
  FitOptions options;
  options.optimise = false;
  options.theta = {1.2, 0.4};
  return GpClassifier::fit(data, options);
}

void expect_load_error(const std::string& path, const std::string& fragment) {
  try {
    load_model(path);
    FAIL() << "expected FileFormatError containing '" << fragment << "'";
  } catch (const FileFormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(ModelFile, RoundTripGivesIdenticalPredictions) {
  const GpClassifier model = trained();
  const std::string path = test::temp_path("model.gpm");
  save_model(model, path);
  const GpClassifier loaded = load_model(path);
  EXPECT_EQ(loaded.class_names(), model.class_names());
  EXPECT_EQ(loaded.theta().log_signal_variance, model.theta().log_signal_variance);
  EXPECT_EQ(loaded.theta().log_length_scale, model.theta().log_length_scale);
  EXPECT_EQ(loaded.jitter(), model.jitter());
  EXPECT_EQ(loaded.standardizer().constant_features(), model.standardizer().constant_features());
  const Eigen::MatrixXd points = test::random_clusters(25, 3, 4, 1.5, 77).features;
  const Prediction a = model.predict(points), b = loaded.predict(points);
  EXPECT_EQ(a.probabilities, b.probabilities);  // bit for bit
  EXPECT_EQ(a.latent.mean, b.latent.mean);
  EXPECT_EQ(a.labels, b.labels);
  std::filesystem::remove(path);
}

TEST(ModelFile, RejectsOtherVersionsTruncationAndCorruption) {
  const std::string path = test::temp_path("model_bad.gpm");
  save_model(trained(), path);
  const std::string good = test::read_text(path);

  std::string other_version = good;
  other_version.replace(other_version.find("format_version 1"), 16, "format_version 2");
  test::write_text(path, other_version);
  expect_load_error(path, "format version 2 is not supported");

  test::write_text(path, good.substr(0, good.size() / 2));
  expect_load_error(path, "");

  test::write_text(path, good.substr(0, good.rfind("end\n")));
  expect_load_error(path, "truncated");

  std::string corrupt = good;
  corrupt.replace(corrupt.find("jitter ") + 7, 1, "x");
  test::write_text(path, corrupt);
  expect_load_error(path, ":6: 'jitter'");

  test::write_text(path, "not a model\n");
  expect_load_error(path, "not a gpipm_learning model file");

  test::write_text(path, "");
  expect_load_error(path, "truncated");

  std::filesystem::remove(path);
  expect_load_error(path, "cannot open");
}

}  // namespace
