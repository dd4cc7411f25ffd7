#include "libsvm_handles.hpp"

#include "gpipm_learning/errors.hpp"

namespace gpipm_learning::detail {

namespace {
// libsvm prints optimisation progress to stdout unless given a sink.
void discard_libsvm_output(const char*) {}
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

void fill_nodes(const Eigen::Ref<const Eigen::RowVectorXd>& x, std::vector<svm_node>& nodes) {
  const Eigen::Index d = x.size();
  nodes.resize(static_cast<std::size_t>(d + 1));
  for (Eigen::Index j = 0; j < d; ++j) nodes[static_cast<std::size_t>(j)] = svm_node{static_cast<int>(j + 1), x(j)};
  nodes[static_cast<std::size_t>(d)] = svm_node{-1, 0.0};
}

}  // namespace gpipm_learning::detail
