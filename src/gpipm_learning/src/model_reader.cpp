#include "model_reader.hpp"

#include "gpipm_learning/errors.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace gpipm::learning::detail {

const char* const kGpClassifierKind = "gp_classifier";
const char* const kSvmClassifierKind = "svm_classifier";

namespace {
const std::string kMagicPrefix = "gpipm_learning ";
}  // namespace

std::string format_double(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

ModelReader::ModelReader(const std::string& path) : path_(path), in_(path) {
  if (std::filesystem::is_directory(path)) throw FileFormatError(path + ": is a directory, not a model file");
  if (!in_) throw FileFormatError(path + ": cannot open model file");
}

void ModelReader::fail(const std::string& what) const {
  throw FileFormatError(path_ + ":" + std::to_string(line_number_) + ": " + what);
}

std::string ModelReader::next_line(const std::string& expected) {
  std::string line;
  if (!std::getline(in_, line)) {
    ++line_number_;
    fail("file ends early (truncated?), expected " + expected);
  }
  ++line_number_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

std::string ModelReader::keyed(const std::string& key) {
  const std::string line = next_line("'" + key + "'");
  if (line.compare(0, key.size(), key) != 0 || (line.size() > key.size() && line[key.size()] != ' ')) {
    fail("expected '" + key + "', found '" + line.substr(0, 60) + "'");
  }
  return line.size() > key.size() ? line.substr(key.size() + 1) : std::string();
}

std::vector<double> ModelReader::numbers(const std::string& key, std::size_t count) {
  std::istringstream fields(keyed(key));
  std::vector<double> values;
  std::string token;
  while (fields >> token) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || errno != 0 || !std::isfinite(v)) {
      fail("'" + key + "': value '" + token + "' is not a finite number");
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    fail("'" + key + "': expected " + std::to_string(count) + " values, found " + std::to_string(values.size()));
  }
  return values;
}

long ModelReader::integer(const std::string& key, long min, long max) {
  const std::string text = keyed(key);
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || v < min || v > max) {
    fail("'" + key + "': '" + text + "' is not an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return v;
}

std::vector<long> ModelReader::integers(const std::string& key, std::size_t count, long min, long max) {
  std::istringstream fields(keyed(key));
  std::vector<long> values;
  std::string token;
  while (fields >> token) {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(token.c_str(), &end, 10);
    if (end != token.c_str() + token.size() || errno != 0 || v < min || v > max) {
      fail("'" + key + "': value '" + token + "' is not an integer in [" + std::to_string(min) + ", " +
           std::to_string(max) + "]");
    }
    values.push_back(v);
  }
  if (values.size() != count) {
    fail("'" + key + "': expected " + std::to_string(count) + " values, found " + std::to_string(values.size()));
  }
  return values;
}

void ModelReader::expect_kind(const std::string& kind, const std::string& other_kind_hint) {
  const std::string magic = next_line("the magic line");
  if (magic == kMagicPrefix + kind) return;
  if (magic.compare(0, kMagicPrefix.size(), kMagicPrefix) == 0 && magic.size() > kMagicPrefix.size()) {
    fail("holds a " + magic.substr(kMagicPrefix.size(), 60) + " model, not a " + kind + " one (" + other_kind_hint +
         ")");
  }
  fail("not a gpipm_learning model file (first line '" + magic.substr(0, 60) + "')");
}

void ModelReader::expect_version(int supported) {
  const long version = integer("format_version", 0, 1000000);
  if (version != supported) {
    fail("model format version " + std::to_string(version) + " is not supported (this library reads version " +
         std::to_string(supported) + ")");
  }
}

void check_class_names_savable(const std::vector<std::string>& names, const std::string& path) {
  for (const std::string& name : names) {
    if (name.find('\n') != std::string::npos || name.find('\r') != std::string::npos) {
      throw FileFormatError(path + ": class name '" + name + "' contains a line break and cannot be saved");
    }
  }
}

void write_class_names(std::ostream& out, const std::vector<std::string>& names) {
  out << "classes " << names.size() << "\n";
  for (const std::string& name : names) out << "class " << name << "\n";
}

std::vector<std::string> read_class_names(ModelReader& in) {
  const long classes = in.integer("classes", 2, 100000);
  std::vector<std::string> names;
  for (long c = 0; c < classes; ++c) names.push_back(in.keyed("class"));
  return names;
}

void write_standardizer(std::ostream& out, const Standardizer& st) {
  out << "dimension " << st.dimension() << "\n";
  out << "standardizer_mean";
  for (Eigen::Index j = 0; j < st.mean().size(); ++j) out << ' ' << format_double(st.mean()(j));
  out << "\nstandardizer_scale";
  for (Eigen::Index j = 0; j < st.scale().size(); ++j) out << ' ' << format_double(st.scale()(j));
  out << "\nconstant_features " << st.constant_features().size();
  for (int j : st.constant_features()) out << ' ' << j;
  out << "\n";
}

Standardizer read_standardizer(ModelReader& in) {
  const long d = in.integer("dimension", 1, 100000000);
  const std::vector<double> mean = in.numbers("standardizer_mean", static_cast<std::size_t>(d));
  const std::vector<double> scale = in.numbers("standardizer_scale", static_cast<std::size_t>(d));
  std::istringstream cf(in.keyed("constant_features"));
  long count = -1;
  cf >> count;
  std::vector<int> constant;
  int j = 0;
  while (cf >> j) {
    if (j < 0 || j >= d) in.fail("constant feature index " + std::to_string(j) + " out of range");
    constant.push_back(j);
  }
  if (!cf.eof() || count != static_cast<long>(constant.size())) {
    in.fail("'constant_features': count does not match the indices");
  }
  for (double s : scale)
    if (!(s > 0.0)) in.fail("'standardizer_scale': scales must be positive");
  try {
    return Standardizer(Eigen::Map<const Eigen::VectorXd>(mean.data(), d),
                        Eigen::Map<const Eigen::VectorXd>(scale.data(), d), constant);
  } catch (const DataError& e) {
    in.fail(std::string("the standardiser is inconsistent: ") + e.what());
  }
}

std::string read_model_kind(const std::string& path) {
  ModelReader in(path);
  const std::string magic = in.next_line("the magic line");
  if (magic.compare(0, kMagicPrefix.size(), kMagicPrefix) != 0 || magic.size() == kMagicPrefix.size()) {
    in.fail("not a gpipm_learning model file (first line '" + magic.substr(0, 60) + "')");
  }
  return magic.substr(kMagicPrefix.size());
}

}  // namespace gpipm::learning::detail
