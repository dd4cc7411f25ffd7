#include "test_support.hpp"

#include "gpipm_learning/csv_dataset.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/standardizer.hpp"
#include "gpipm_learning/stratified_folds.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace gpipm::learning;

namespace {

#define REQUIRE_FILE(var, name)                                                                        \
  const std::string var = test::classification_file(name);                                             \
  if (var.empty()) GTEST_SKIP() << name << " not found under " << test::data_dir() << " (set GPIPM_DATA)"

TEST(CsvDataset, Iris) {
  REQUIRE_FILE(path, "iris.csv");
  const Dataset d = read_csv_dataset(path);
  EXPECT_EQ(d.size(), 150u);
  EXPECT_EQ(d.dimension(), 4);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"setosa", "versicolor", "virginica"}));
  EXPECT_EQ(d.class_counts(), (std::vector<std::size_t>{50, 50, 50}));
  EXPECT_DOUBLE_EQ(d.features(0, 0), 5.1);
  EXPECT_DOUBLE_EQ(d.features(149, 3), 1.8);
  EXPECT_EQ(d.labels.back(), 2);
}

TEST(CsvDataset, Wine) {
  REQUIRE_FILE(path, "wine_data.csv");
  const Dataset d = read_csv_dataset(path);
  EXPECT_EQ(d.size(), 178u);
  EXPECT_EQ(d.dimension(), 13);
  EXPECT_EQ(d.num_classes(), 3);
  EXPECT_DOUBLE_EQ(d.features(0, 12), 1065.0);
}

TEST(CsvDataset, GlassWithHeaderAndTypeColumn) {
  REQUIRE_FILE(path, "Glass.csv");
  const Dataset d = read_csv_dataset(path);
  EXPECT_EQ(d.size(), 214u);
  EXPECT_EQ(d.dimension(), 9);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"1", "2", "3", "5", "6", "7"}));
  EXPECT_EQ(d.feature_names.front(), "RI");
  EXPECT_EQ(d.feature_names.back(), "Fe");
  EXPECT_EQ(d.labels[0], 0);
}

TEST(CsvDataset, GzippedDigitsWithoutHeader) {
  REQUIRE_FILE(path, "digits.csv.gz");
  const Dataset d = read_csv_dataset(path);
  EXPECT_EQ(d.size(), 1797u);
  EXPECT_EQ(d.dimension(), 64);
  EXPECT_EQ(d.num_classes(), 10);
  EXPECT_EQ(d.class_names.front(), "0");
  EXPECT_EQ(d.class_names.back(), "9");
  EXPECT_DOUBLE_EQ(d.features(0, 2), 5.0);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string p = test::temp_path(name);
  std::ofstream(p) << text;
  return p;
}

void expect_format_error(const std::string& text, const std::string& fragment) {
  const std::string p = write_temp("bad.csv", text);
  try {
    read_csv_dataset(p);
    ADD_FAILURE() << "expected FileFormatError for:\n" << text;
  } catch (const FileFormatError& e) {
    EXPECT_NE(std::string(e.what()).find(p + fragment), std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}

TEST(CsvDataset, ErrorsNameFileLineAndColumn) {
  expect_format_error("3,2,a,b\n1,2,0\n1,x,1\n3,4,0\n", ":3: column 2: 'x' is not a number");
  expect_format_error("3,2,a,b\n1,2,0\n1,3,1\n", ": the header announces 3 examples but 2 data lines follow");
  expect_format_error("2,2,a,b\n1,2,0\n1,3,2\n", ":3: column 3: label '2' is not a class index in [0, 2)");
  expect_format_error("2,2,a,b\n1,2,0\n1,3\n", ":3: expected 3 fields, found 2");
  expect_format_error("x,y,label\n1,nan,a\n", ":2: column 2: value 'nan' is not finite");
  expect_format_error("", ": the file is empty");
  // A header claiming 10^16 features is refused by the rows' width, before any matrix is sized (bench/fuzz).
  expect_format_error("2,22222222222222150,u,0\n2.30\n5.4,3.9\n", ":2: expected 22222222222222151 fields, found 1");
  try {
    read_csv_dataset("/nonexistent/file.csv");
    ADD_FAILURE();
  } catch (const FileFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.csv: cannot open"), std::string::npos);
  }
}

TEST(CsvDataset, WordLabelsAndGroupColumn) {
  const std::string p = write_temp("words.csv", "h1,h2,instance,label\n1,2,mug_a,mug\n3,4,can_a,can\n5,6,mug_b,mug\n");
  const Dataset d = read_csv_dataset(p);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"mug", "can"}));
  EXPECT_EQ(d.labels, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(d.groups, (std::vector<std::string>{"mug_a", "can_a", "mug_b"}));
  EXPECT_EQ(d.dimension(), 2);
  std::filesystem::remove(p);
}

TEST(Standardizer, PopulationStdAndConstantFeatures) {
  Eigen::MatrixXd x(4, 2);
  x << 1, 5, 2, 5, 3, 5, 4, 5;
  const Standardizer s = Standardizer::fit(x);
  EXPECT_DOUBLE_EQ(s.mean()(0), 2.5);
  EXPECT_DOUBLE_EQ(s.scale()(0), std::sqrt(1.25));  // population, not sample, std
  EXPECT_EQ(s.constant_features(), std::vector<int>{1});
  const Eigen::MatrixXd z = s.transform(x);
  EXPECT_NEAR(z.col(0).mean(), 0.0, 1e-15);
  EXPECT_NEAR(std::sqrt(z.col(0).squaredNorm() / 4), 1.0, 1e-15);
  EXPECT_TRUE(z.col(1).isZero());
  EXPECT_THROW(s.transform(Eigen::MatrixXd::Zero(1, 3)), DataError);
  EXPECT_THROW(Standardizer::fit(Eigen::MatrixXd(0, 2)), DataError);
}

TEST(StratifiedFolds, BalancedDisjointAndComplete) {
  std::vector<int> labels;
  for (int i = 0; i < 50; ++i) labels.push_back(i < 30 ? 0 : (i < 45 ? 1 : 2));
  const auto folds = stratified_folds(labels, 5, 3);
  ASSERT_EQ(folds.size(), 5u);
  std::vector<int> seen(50, 0);
  for (const auto& f : folds) {
    EXPECT_EQ(f.size(), 10u);
    int class0 = 0, class1 = 0;
    for (std::size_t i : f) {
      ++seen[i];
      class0 += labels[i] == 0;
      class1 += labels[i] == 1;
    }
    EXPECT_EQ(class0, 6);
    EXPECT_EQ(class1, 3);
    EXPECT_EQ(complement_indices(50, f).size(), 40u);
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  EXPECT_EQ(stratified_folds(labels, 5, 3), folds);  // deterministic
  EXPECT_THROW(stratified_folds(labels, 1), DataError);
}

}  // namespace
