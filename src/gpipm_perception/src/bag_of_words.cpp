#include "gpipm_perception/bag_of_words.hpp"

#include <stdexcept>
#include <string>

namespace gpipm::perception {

Eigen::VectorXf encode(const Codebook& codebook, const Eigen::MatrixXf& fpfh, Pooling pooling) {
  Eigen::VectorXf code = Eigen::VectorXf::Zero(codebook.words());
  if (fpfh.rows() == 0) return code;
  if (fpfh.cols() != codebook.dimension())
    throw std::invalid_argument("bag of words: features have " + std::to_string(fpfh.cols()) +
                                " columns, the codebook's dimension is " + std::to_string(codebook.dimension()));
  if (!fpfh.allFinite()) throw std::invalid_argument("bag of words: features contain non-finite values");
  const Eigen::VectorXi words = codebook.assign(fpfh);
  for (Eigen::Index i = 0; i < words.size(); ++i) {
    if (pooling == Pooling::max)
      code[words[i]] = 1.0f;
    else
      code[words[i]] += 1.0f;
  }
  code /= code.norm();  // at least one entry is positive here
  return code;
}

bool is_empty_code(const Eigen::VectorXf& code) { return code.size() == 0 || (code.array() == 0.0f).all(); }

}  // namespace gpipm::perception
