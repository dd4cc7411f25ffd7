#pragma once

#include "gpipm_learning/standardizer.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gpipm::learning {

// Everything a trained SvmClassifier consists of, as plain data without libsvm types: what a model file stores
// and all SvmClassifier needs to be rebuilt with identical predictions. k is the number of classes libsvm
// trained on, l the number of support vectors, d the dimension; pairs of classes are ordered (0,1), (0,2), ...,
// (0,k-1), (1,2), ..., (k-2,k-1) as in libsvm.
struct SvmModelParts {
  std::vector<std::string> class_names;    // our classes, in the training set's order
  Standardizer standardizer;               // raw features -> the standardised features libsvm saw
  double c = 0.0;                          // chosen C (not needed to predict; kept for reports)
  double gamma = 0.0;                      // RBF kernel exp(-gamma |x1 - x2|^2)
  double inner_accuracy = 0.0;             // of the chosen grid point; 0 without a search
  std::vector<int> libsvm_classes;         // k: libsvm's class j is our class libsvm_classes[j]
  std::vector<int> support_vector_counts;  // k: support vectors of each libsvm class (they are grouped so)
  Eigen::MatrixXd support_vectors;         // l x d, standardised
  Eigen::MatrixXd dual_coefficients;       // l x (k - 1): libsvm's sv_coef, transposed
  Eigen::VectorXd rho;                     // k(k-1)/2 offsets of the pairwise decision functions
  Eigen::VectorXd platt_a;                 // k(k-1)/2 pairwise Platt sigmoids 1 / (1 + exp(A f + B))
  Eigen::VectorXd platt_b;                 //   (libsvm's probA and probB)
};

}  // namespace gpipm::learning
