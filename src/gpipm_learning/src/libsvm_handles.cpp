#include "libsvm_handles.hpp"

#include "gpipm_learning/errors.hpp"

#include <cstdlib>
#include <new>

namespace gpipm::learning::detail {

namespace {
// libsvm prints optimisation progress to stdout unless given a sink.
void discard_libsvm_output(const char*) {}

// malloc, because libsvm releases its models with free().
template <typename T>
T* allocate_for_libsvm(std::size_t count) {
  void* memory = std::calloc(count == 0 ? 1 : count, sizeof(T));
  if (memory == nullptr) throw std::bad_alloc();
  return static_cast<T*>(memory);
}
}  // namespace

LibsvmProblem::LibsvmProblem(const Eigen::MatrixXd& x, const std::vector<int>& labels) {
  if (static_cast<std::size_t>(x.rows()) != labels.size()) {
    throw DataError("LibsvmProblem: " + std::to_string(x.rows()) + " rows but " + std::to_string(labels.size()) +
                    " labels");
  }
  const Eigen::Index n = x.rows(), d = x.cols();
  nodes_.resize(static_cast<std::size_t>(n * (d + 1)));
  rows_.resize(static_cast<std::size_t>(n));
  targets_.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    svm_node* row = nodes_.data() + i * (d + 1);
    for (Eigen::Index j = 0; j < d; ++j) row[j] = svm_node{static_cast<int>(j + 1), x(i, j)};
    row[d] = svm_node{-1, 0.0};
    rows_[static_cast<std::size_t>(i)] = row;
    targets_[static_cast<std::size_t>(i)] = labels[static_cast<std::size_t>(i)];
  }
  problem_.l = static_cast<int>(n);
  problem_.y = targets_.data();
  problem_.x = rows_.data();
}

svm_parameter rbf_parameters(double c, double gamma, bool probability, double tolerance, double cache_mb) {
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = RBF;
  p.gamma = gamma;
  p.C = c;
  p.eps = tolerance;
  p.cache_size = cache_mb;
  p.shrinking = 1;
  p.probability = probability ? 1 : 0;
  p.nr_weight = 0;
  p.weight_label = nullptr;
  p.weight = nullptr;
  return p;
}

LibsvmModel train_libsvm(const LibsvmProblem& problem, const svm_parameter& parameters, const std::string& what) {
  svm_set_print_string_function(&discard_libsvm_output);
  if (const char* error = svm_check_parameter(&problem.get(), &parameters)) {
    throw LearningError(what + ": libsvm rejects the parameters (C " + std::to_string(parameters.C) + ", gamma " +
                        std::to_string(parameters.gamma) + "): " + error);
  }
  LibsvmModel model(svm_train(&problem.get(), &parameters));
  if (!model) throw LearningError(what + ": svm_train returned no model");
  return model;
}

void copy_libsvm_model(const svm_model& model, int dimension, SvmModelParts& parts) {
  const int k = model.nr_class, l = model.l, pairs = k * (k - 1) / 2;
  parts.libsvm_classes.assign(model.label, model.label + k);
  parts.support_vector_counts.assign(model.nSV, model.nSV + k);
  parts.support_vectors.resize(l, dimension);
  parts.dual_coefficients.resize(l, k - 1);
  for (int i = 0; i < l; ++i) {
    const svm_node* node = model.SV[i];
    for (int j = 0; j < dimension; ++j, ++node) {
      if (node->index != j + 1) {
        throw DataError("libsvm model: support vector " + std::to_string(i) + " lacks feature " + std::to_string(j + 1));
      }
      parts.support_vectors(i, j) = node->value;
    }
    if (node->index != -1) throw DataError("libsvm model: support vector " + std::to_string(i) + " has extra features");
    for (int m = 0; m < k - 1; ++m) parts.dual_coefficients(i, m) = model.sv_coef[m][i];
  }
  parts.rho = Eigen::Map<const Eigen::VectorXd>(model.rho, pairs);
  parts.platt_a = Eigen::Map<const Eigen::VectorXd>(model.probA, pairs);
  parts.platt_b = Eigen::Map<const Eigen::VectorXd>(model.probB, pairs);
}

LibsvmModel build_libsvm_model(const SvmModelParts& parts, const svm_parameter& parameters) {
  const int k = static_cast<int>(parts.libsvm_classes.size());
  const int l = static_cast<int>(parts.support_vectors.rows());
  const int d = static_cast<int>(parts.support_vectors.cols());
  const std::size_t pairs = static_cast<std::size_t>(k * (k - 1) / 2);
  // Owned from the start: if an allocation below throws, the deleter frees what was allocated (free(NULL) is a
  // no-op, so the zeroed pointers of the calloc'ed struct are safe).
  LibsvmModel model(allocate_for_libsvm<svm_model>(1));
  svm_model& m = *model;
  m.param = parameters;
  m.nr_class = k;
  m.l = l;
  m.free_sv = 1;
  m.SV = allocate_for_libsvm<svm_node*>(static_cast<std::size_t>(l));
  svm_node* nodes = allocate_for_libsvm<svm_node>(static_cast<std::size_t>(l) * static_cast<std::size_t>(d + 1));
  for (int i = 0; i < l; ++i) {
    m.SV[i] = nodes + static_cast<std::ptrdiff_t>(i) * (d + 1);
    for (int j = 0; j < d; ++j) m.SV[i][j] = svm_node{j + 1, parts.support_vectors(i, j)};
    m.SV[i][d] = svm_node{-1, 0.0};
  }
  m.sv_coef = allocate_for_libsvm<double*>(static_cast<std::size_t>(k - 1));
  for (int c = 0; c < k - 1; ++c) {
    m.sv_coef[c] = allocate_for_libsvm<double>(static_cast<std::size_t>(l));
    for (int i = 0; i < l; ++i) m.sv_coef[c][i] = parts.dual_coefficients(i, c);
  }
  m.rho = allocate_for_libsvm<double>(pairs);
  m.probA = allocate_for_libsvm<double>(pairs);
  m.probB = allocate_for_libsvm<double>(pairs);
  for (std::size_t p = 0; p < pairs; ++p) {
    m.rho[p] = parts.rho(static_cast<Eigen::Index>(p));
    m.probA[p] = parts.platt_a(static_cast<Eigen::Index>(p));
    m.probB[p] = parts.platt_b(static_cast<Eigen::Index>(p));
  }
  m.label = allocate_for_libsvm<int>(static_cast<std::size_t>(k));
  m.nSV = allocate_for_libsvm<int>(static_cast<std::size_t>(k));
  for (int c = 0; c < k; ++c) {
    m.label[c] = parts.libsvm_classes[static_cast<std::size_t>(c)];
    m.nSV[c] = parts.support_vector_counts[static_cast<std::size_t>(c)];
  }
  return model;
}

void fill_nodes(const Eigen::Ref<const Eigen::RowVectorXd>& x, std::vector<svm_node>& nodes) {
  const Eigen::Index d = x.size();
  nodes.resize(static_cast<std::size_t>(d + 1));
  for (Eigen::Index j = 0; j < d; ++j) nodes[static_cast<std::size_t>(j)] = svm_node{static_cast<int>(j + 1), x(j)};
  nodes[static_cast<std::size_t>(d)] = svm_node{-1, 0.0};
}

}  // namespace gpipm::learning::detail
