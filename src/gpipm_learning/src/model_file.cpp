#include "gpipm_learning/model_file.hpp"

#include "gpipm_learning/errors.hpp"
#include "model_reader.hpp"

#include <cmath>
#include <fstream>
#include <vector>

namespace gpipm::learning {

using detail::format_double;

void save_model(const GpClassifier& model, const std::string& path) {
  detail::check_class_names_savable(model.class_names(), path);
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw FileFormatError(path + ": cannot open model file for writing");
  const Eigen::MatrixXd& x = model.standardized_inputs();
  const Eigen::MatrixXd& f = model.latent_mode();
  out << "gpipm_learning " << detail::kGpClassifierKind << "\n";
  out << "format_version " << kModelFormatVersion << "\n";
  out << "kernel rbf\n";
  out << "log_signal_variance " << format_double(model.theta().log_signal_variance) << "\n";
  out << "log_length_scale " << format_double(model.theta().log_length_scale) << "\n";
  out << "jitter " << format_double(model.jitter()) << "\n";
  detail::write_class_names(out, model.class_names());
  detail::write_standardizer(out, model.standardizer());
  out << "examples " << x.rows() << "\n";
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
  detail::ModelReader in(path);
  in.expect_kind(detail::kGpClassifierKind, "load it with load_svm_model or load_classifier");
  in.expect_version(kModelFormatVersion);
  const std::string kernel = in.keyed("kernel");
  if (kernel != "rbf") in.fail("unknown kernel '" + kernel + "'");
  RbfHyperparameters theta;
  theta.log_signal_variance = in.numbers("log_signal_variance", 1)[0];
  theta.log_length_scale = in.numbers("log_length_scale", 1)[0];
  const double jitter = in.numbers("jitter", 1)[0];
  if (jitter < 0.0) in.fail("negative jitter");
  std::vector<std::string> names = detail::read_class_names(in);
  const long classes = static_cast<long>(names.size());
  Standardizer st = detail::read_standardizer(in);
  const long d = st.dimension();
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
  try {
    return GpClassifier(std::move(st), std::move(x), std::move(labels), std::move(names), theta, jitter, std::move(f));
  } catch (const LearningError& e) {
    throw FileFormatError(path + ": model contents are inconsistent: " + e.what());
  }
}

}  // namespace gpipm::learning
