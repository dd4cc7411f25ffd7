#pragma once

// The line-oriented text shared by the model files (private to the library): the reader that names file and
// line in every error, and the parts both the GP and the SVM files store (magic line, version, classes,
// standardiser).

#include "gpipm_learning/standardizer.hpp"

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace gpipm::learning::detail {

// The first line of a model file is "gpipm_learning <kind>"; these are the kinds.
extern const char* const kGpClassifierKind;
extern const char* const kSvmClassifierKind;

// 17 significant digits: reading the text back with strtod gives the same double.
std::string format_double(double v);

class ModelReader {
 public:
  // Throws FileFormatError if the file cannot be opened.
  explicit ModelReader(const std::string& path);

  [[noreturn]] void fail(const std::string& what) const;

  // The next line without its line break; fails with "file ends early (truncated?)" at the end.
  std::string next_line(const std::string& expected);
  // A line "key rest..."; returns rest.
  std::string keyed(const std::string& key);
  // A line "key v_1 ... v_count" of finite numbers.
  std::vector<double> numbers(const std::string& key, std::size_t count);
  // A line "key n", n an integer in [min, max].
  long integer(const std::string& key, long min, long max);
  // A line "key n_1 ... n_count" of integers in [min, max].
  std::vector<long> integers(const std::string& key, std::size_t count, long min, long max);

  // The magic line "gpipm_learning <kind>"; a model file of another kind fails with a message naming both
  // kinds and `other_kind_hint` (what to load it with).
  void expect_kind(const std::string& kind, const std::string& other_kind_hint);
  // "format_version n"; fails unless n == supported.
  void expect_version(int supported);

 private:
  std::string path_;
  std::ifstream in_;
  long line_number_ = 0;
};

// "classes N" then N lines "class NAME". Check the names before opening the file: a name with a line break
// throws FileFormatError naming `path`.
void check_class_names_savable(const std::vector<std::string>& names, const std::string& path);
void write_class_names(std::ostream& out, const std::vector<std::string>& names);
std::vector<std::string> read_class_names(ModelReader& in);

// "dimension d", "standardizer_mean ...", "standardizer_scale ...", "constant_features k i_1 ... i_k".
void write_standardizer(std::ostream& out, const Standardizer& standardizer);
Standardizer read_standardizer(ModelReader& in);

// Reads only the magic line: the kind after "gpipm_learning ". Throws FileFormatError for a missing file or a
// file that is not a gpipm_learning model file.
std::string read_model_kind(const std::string& path);

}  // namespace gpipm::learning::detail
