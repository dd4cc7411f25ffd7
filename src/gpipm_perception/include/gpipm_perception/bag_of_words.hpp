#pragma once
// Chapter 5.3.2, object level: one vector per object view from its FPFH rows, by nearest-word assignment,
// pooling over the points and L2 normalisation.
#include <Eigen/Core>

#include "gpipm_perception/codebook.hpp"

namespace gpipm::perception {

enum class Pooling {
  max,  // entry = 1 when at least one point is assigned to the word (hard assignment), the thesis's choice
  sum,  // entry = number of points assigned to the word
};

// A codebook.words() vector of unit L2 norm. An object without FPFH rows gives the zero vector (see
// is_empty_code), never NaN. Throws std::invalid_argument when the columns differ from codebook.dimension().
Eigen::VectorXf encode(const Codebook& codebook, const Eigen::MatrixXf& fpfh, Pooling pooling = Pooling::max);

// The flag for an object that had no points: true exactly for the zero vector encode returns then.
bool is_empty_code(const Eigen::VectorXf& code);

}  // namespace gpipm::perception
