#include "gpipm_learning/model_file.hpp"

#include "gpipm_learning/errors.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace gpipm_learning {

namespace {

const char* const kMagic = "gpipm_learning gp_classifier";

std::string format_double(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

// Line-oriented reader that knows where it is, for error messages.
class ModelReader {
 public:
  explicit ModelReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw FileFormatError(path + ": cannot open model file");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw FileFormatError(path_ + ":" + std::to_string(line_number_) + ": " + what);
  }

  std::string next_line(const std::string& expected) {
    std::string line;
    if (!std::getline(in_, line)) {
      ++line_number_;
      fail("file ends early (truncated?), expected " + expected);
    }
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  }

  // A line "key rest..."; returns rest.
  std::string keyed(const std::string& key) {
    const std::string line = next_line("'" + key + "'");
    if (line.compare(0, key.size(), key) != 0 || (line.size() > key.size() && line[key.size()] != ' ')) {
      fail("expected '" + key + "', found '" + line.substr(0, 60) + "'");
    }
    return line.size() > key.size() ? line.substr(key.size() + 1) : std::string();
  }

  std::vector<double> numbers(const std::string& key, std::size_t count) {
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

  long integer(const std::string& key, long min, long max) {
    const std::string text = keyed(key);
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno != 0 || v < min || v > max) {
      fail("'" + key + "': '" + text + "' is not an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return v;
  }

 private:
  std::string path_;
  std::ifstream in_;
  long line_number_ = 0;
};

}  // namespace

void save_model(const GpClassifier& model, const std::string& path) {
  for (const std::string& name : model.class_names()) {
    if (name.find('\n') != std::string::npos || name.find('\r') != std::string::npos) {
      throw FileFormatError(path + ": class name '" + name + "' contains a line break and cannot be saved");
    }
  }
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw FileFormatError(path + ": cannot open model file for writing");
  const Standardizer& st = model.standardizer();
  const Eigen::MatrixXd& x = model.standardized_inputs();
  const Eigen::MatrixXd& f = model.latent_mode();
  out << kMagic << "\n";
  out << "format_version " << kModelFormatVersion << "\n";
  out << "kernel rbf\n";
  out << "log_signal_variance " << format_double(model.theta().log_signal_variance) << "\n";
  out << "log_length_scale " << format_double(model.theta().log_length_scale) << "\n";
  out << "jitter " << format_double(model.jitter()) << "\n";
  out << "classes " << model.num_classes() << "\n";
  for (const std::string& name : model.class_names()) out << "class " << name << "\n";
  out << "dimension " << model.dimension() << "\n";
  out << "standardizer_mean";
  for (Eigen::Index j = 0; j < st.mean().size(); ++j) out << ' ' << format_double(st.mean()(j));
  out << "\nstandardizer_scale";
  for (Eigen::Index j = 0; j < st.scale().size(); ++j) out << ' ' << format_double(st.scale()(j));
  out << "\nconstant_features " << st.constant_features().size();
  for (int j : st.constant_features()) out << ' ' << j;
  out << "\nexamples " << x.rows() << "\n";
  // One line per training example: label, its C latent mode values, then its d standardised inputs.
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    out << "example " << model.labels()[static_cast<std::size_t>(i)];
    for (Eigen::Index c = 0; c < f.cols(); ++c) out << ' ' << format_double(f(i, c));
    for (Eigen::Index j = 0; j < x.cols(); ++j) out << ' ' << format_double(x(i, j));
    out << "\n";
  }
  out << "end\n";
  out.flush();
  if (!out) throw FileFormatError(path + ": write failed");
}

GpClassifier load_model(const std::string& path) {
  ModelReader in(path);
  const std::string magic = in.next_line("the magic line");
  if (magic != kMagic) in.fail("not a gpipm_learning model file (first line '" + magic.substr(0, 60) + "')");
  const long version = in.integer("format_version", 0, 1000000);
  if (version != kModelFormatVersion) {
    in.fail("model format version " + std::to_string(version) + " is not supported (this library reads version " +
            std::to_string(kModelFormatVersion) + ")");
  }
  const std::string kernel = in.keyed("kernel");
  if (kernel != "rbf") in.fail("unknown kernel '" + kernel + "'");
  RbfHyperparameters theta;
  theta.log_signal_variance = in.numbers("log_signal_variance", 1)[0];
  theta.log_length_scale = in.numbers("log_length_scale", 1)[0];
  const double jitter = in.numbers("jitter", 1)[0];
  if (jitter < 0.0) in.fail("negative jitter");
  const long classes = in.integer("classes", 2, 100000);
  std::vector<std::string> names;
  for (long c = 0; c < classes; ++c) names.push_back(in.keyed("class"));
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
  if (count != static_cast<long>(constant.size())) in.fail("'constant_features': count does not match the indices");
  for (double s : scale)
    if (!(s > 0.0)) in.fail("'standardizer_scale': scales must be positive");
  const long n = in.integer("examples", 1, 100000000);
  Eigen::MatrixXd x(n, d), f(n, classes);
  std::vector<int> labels(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    const std::vector<double> row = in.numbers("example", static_cast<std::size_t>(1 + classes + d));
    const double label = row[0];
    if (label != std::floor(label) || label < 0 || label >= static_cast<double>(classes)) {
      in.fail("example " + std::to_string(i) + ": label " + format_double(label) + " is not a class index");
    }
    labels[static_cast<std::size_t>(i)] = static_cast<int>(label);
    for (long c = 0; c < classes; ++c) f(i, c) = row[static_cast<std::size_t>(1 + c)];
    for (long k = 0; k < d; ++k) x(i, k) = row[static_cast<std::size_t>(1 + classes + k)];
  }
  if (in.next_line("'end'") != "end") in.fail("expected 'end' after the examples");
  Standardizer st(Eigen::Map<const Eigen::VectorXd>(mean.data(), d), Eigen::Map<const Eigen::VectorXd>(scale.data(), d),
                  constant);
  try {
    return GpClassifier(std::move(st), std::move(x), std::move(labels), std::move(names), theta, jitter, std::move(f));
  } catch (const LearningError& e) {
    throw FileFormatError(path + ": model contents are inconsistent: " + e.what());
  }
}

}  // namespace gpipm_learning
