#include "gpipm_learning/svm_model_file.hpp"

#include "gpipm_learning/errors.hpp"
#include "model_reader.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace gpipm::learning {

using detail::format_double;

namespace {

void write_values(std::ostream& out, const char* key, const Eigen::VectorXd& values) {
  out << key;
  for (Eigen::Index i = 0; i < values.size(); ++i) out << ' ' << format_double(values(i));
  out << "\n";
}

Eigen::VectorXd read_values(detail::ModelReader& in, const char* key, std::size_t count) {
  const std::vector<double> values = in.numbers(key, count);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(count));
}

}  // namespace

void save_svm_model(const SvmClassifier& model, const std::string& path) {
  const SvmModelParts parts = model.parts();  // throws before fit()
  detail::check_class_names_savable(parts.class_names, path);
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw FileFormatError(path + ": cannot open model file for writing");
  const Eigen::Index l = parts.support_vectors.rows();
  out << "gpipm_learning " << detail::kSvmClassifierKind << "\n";
  out << "format_version " << kSvmModelFormatVersion << "\n";
  out << "svm_type c_svc\n";
  out << "kernel rbf\n";
  out << "c " << format_double(parts.c) << "\n";
  out << "gamma " << format_double(parts.gamma) << "\n";
  out << "inner_accuracy " << format_double(parts.inner_accuracy) << "\n";
  detail::write_class_names(out, parts.class_names);
  detail::write_standardizer(out, parts.standardizer);
  out << "nr_class " << parts.libsvm_classes.size() << "\n";
  out << "libsvm_classes";
  for (int c : parts.libsvm_classes) out << ' ' << c;
  out << "\nsupport_vector_counts";
  for (int n : parts.support_vector_counts) out << ' ' << n;
  out << "\n";
  write_values(out, "rho", parts.rho);
  write_values(out, "prob_a", parts.platt_a);
  write_values(out, "prob_b", parts.platt_b);
  out << "support_vectors " << l << "\n";
  // One line per support vector: its k - 1 dual coefficients, then its d standardised features.
  for (Eigen::Index i = 0; i < l; ++i) {
    out << "sv";
    for (Eigen::Index m = 0; m < parts.dual_coefficients.cols(); ++m) out << ' ' << format_double(parts.dual_coefficients(i, m));
    for (Eigen::Index j = 0; j < parts.support_vectors.cols(); ++j) out << ' ' << format_double(parts.support_vectors(i, j));
    out << "\n";
  }
  out << "end\n";
  out.flush();
  if (!out) throw FileFormatError(path + ": write failed");
}

SvmClassifier load_svm_model(const std::string& path) {
  detail::ModelReader in(path);
  in.expect_kind(detail::kSvmClassifierKind, "load it with load_model or load_classifier");
  in.expect_version(kSvmModelFormatVersion);
  const std::string svm_type = in.keyed("svm_type");
  if (svm_type != "c_svc") in.fail("unknown SVM type '" + svm_type + "'");
  const std::string kernel = in.keyed("kernel");
  if (kernel != "rbf") in.fail("unknown kernel '" + kernel + "'");
  SvmModelParts parts;
  parts.c = in.numbers("c", 1)[0];
  if (!(parts.c > 0.0)) in.fail("'c': C must be positive");
  parts.gamma = in.numbers("gamma", 1)[0];
  if (!(parts.gamma > 0.0)) in.fail("'gamma': gamma must be positive");
  parts.inner_accuracy = in.numbers("inner_accuracy", 1)[0];
  parts.class_names = detail::read_class_names(in);
  const long classes = static_cast<long>(parts.class_names.size());
  parts.standardizer = detail::read_standardizer(in);
  const long d = parts.standardizer.dimension();

  const long k = in.integer("nr_class", 2, classes);
  for (long c : in.integers("libsvm_classes", static_cast<std::size_t>(k), 0, classes - 1)) {
    parts.libsvm_classes.push_back(static_cast<int>(c));
  }
  for (long n : in.integers("support_vector_counts", static_cast<std::size_t>(k), 0, 1000000000)) {
    parts.support_vector_counts.push_back(static_cast<int>(n));
  }
  const std::size_t pairs = static_cast<std::size_t>(k * (k - 1) / 2);
  parts.rho = read_values(in, "rho", pairs);
  parts.platt_a = read_values(in, "prob_a", pairs);
  parts.platt_b = read_values(in, "prob_b", pairs);
  // The per-class counts bound the total before any memory is reserved for it: a damaged count fails here, with
  // the file and line, instead of as an allocation failure.
  long counted = 0;
  for (int n : parts.support_vector_counts) counted += n;
  const long l = in.integer("support_vectors", 1, std::max<long>(1, counted));
  if (l != counted)
    in.fail("support_vectors " + std::to_string(l) + " is not the sum of support_vector_counts (" +
            std::to_string(counted) + ")");
  parts.dual_coefficients.resize(l, k - 1);
  parts.support_vectors.resize(l, d);
  for (long i = 0; i < l; ++i) {
    const std::vector<double> row = in.numbers("sv", static_cast<std::size_t>(k - 1 + d));
    for (long m = 0; m < k - 1; ++m) parts.dual_coefficients(i, m) = row[static_cast<std::size_t>(m)];
    for (long j = 0; j < d; ++j) parts.support_vectors(i, j) = row[static_cast<std::size_t>(k - 1 + j)];
  }
  if (in.next_line("'end'") != "end") in.fail("expected 'end' after the support vectors");
  try {
    return SvmClassifier(parts);
  } catch (const DataError& e) {
    throw FileFormatError(path + ": model contents are inconsistent: " + e.what());
  }
}

}  // namespace gpipm::learning
