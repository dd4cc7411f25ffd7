#pragma once

// RAII owners of libsvm's C structures (private to the library).

#include "gpipm_learning/svm_model_parts.hpp"

#include <libsvm/svm.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace gpipm::learning::detail {

// An svm_problem with its node storage. A model trained by svm_train points into this storage for its
// support vectors, so the problem must outlive every model trained on it.
class LibsvmProblem {
 public:
  // Rows of `x` (n x d) with labels; every feature becomes a node (1-based index), then the terminator.
  LibsvmProblem(const Eigen::MatrixXd& x, const std::vector<int>& labels);
  LibsvmProblem(const LibsvmProblem&) = delete;
  LibsvmProblem& operator=(const LibsvmProblem&) = delete;

  const svm_problem& get() const { return problem_; }
  int size() const { return problem_.l; }

 private:
  std::vector<svm_node> nodes_;
  std::vector<svm_node*> rows_;
  std::vector<double> targets_;
  svm_problem problem_{};
};

struct LibsvmModelDeleter {
  void operator()(svm_model* model) const { svm_free_and_destroy_model(&model); }
};
using LibsvmModel = std::unique_ptr<svm_model, LibsvmModelDeleter>;

// C-SVC with an RBF kernel.
svm_parameter rbf_parameters(double c, double gamma, bool probability, double tolerance, double cache_mb);

// Checks the parameters against the problem (svm_check_parameter) and trains with libsvm's printing
// silenced. Throws LearningError with libsvm's message, `what` first.
LibsvmModel train_libsvm(const LibsvmProblem& problem, const svm_parameter& parameters, const std::string& what);

// Copies libsvm's part of a trained model (classes, support vectors, coefficients, rho, Platt parameters) into
// `parts`; the support vectors must all have the nodes 1..d of LibsvmProblem (DataError otherwise).
void copy_libsvm_model(const svm_model& model, int dimension, SvmModelParts& parts);

// A model with `parameters` and libsvm's part of `parts` (sizes already checked), laid out as svm_load_model
// lays out its models (every array malloc'ed, the support vectors in one block, free_sv = 1), so
// svm_free_and_destroy_model releases it like a loaded one.
LibsvmModel build_libsvm_model(const SvmModelParts& parts, const svm_parameter& parameters);

// Fills `nodes` (size d + 1) with one example for svm_predict*.
void fill_nodes(const Eigen::Ref<const Eigen::RowVectorXd>& x, std::vector<svm_node>& nodes);

}  // namespace gpipm::learning::detail
