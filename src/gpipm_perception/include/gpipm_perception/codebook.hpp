#pragma once
// The visual vocabulary of the bag of words: k-means centres of FPFH rows from training objects, saved as a
// versioned text file that is checked line by line on load.
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace gpipm::perception {

class CodebookError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct KMeansOptions {
  int max_iterations = 50;
  // Stop when no assignment changes or the inertia improves by less than this fraction.
  double relative_tolerance = 1e-4;
};

// Called after the initialisation (iteration 0) and after every Lloyd iteration, with the sum of squared
// distances of the rows to their nearest centre.
using KMeansProgress = std::function<void(int iteration, double inertia)>;

class Codebook {
 public:
  Codebook() = default;
  // words x dimension; throws std::invalid_argument when empty or not finite.
  explicit Codebook(Eigen::MatrixXf centres);

  // Own k-means (not OpenCV's): k-means++ seeding from a std::mt19937_64 seeded with `seed`, then Lloyd
  // iterations; an emptied cluster is re-seeded with the row farthest from its centre. Same input and seed ->
  // same codebook. Throws std::invalid_argument for fewer distinct-enough rows than words, or non-finite rows.
  static Codebook learn(const Eigen::MatrixXf& features, int words = 256, uint64_t seed = 1,
                        const KMeansProgress& progress = {}, const KMeansOptions& options = {});

  int words() const { return static_cast<int>(centres_.rows()); }
  int dimension() const { return static_cast<int>(centres_.cols()); }
  const Eigen::MatrixXf& centres() const { return centres_; }

  // Index of the centre nearest (Euclidean) to `row`; ties go to the lower index.
  int nearest(const Eigen::Ref<const Eigen::RowVectorXf>& row) const;
  // nearest() for every row, computed in blocks with one matrix product each.
  Eigen::VectorXi assign(const Eigen::MatrixXf& rows) const;

  // Throws CodebookError naming the file when it cannot be written.
  void save(const std::string& path) const;
  // Throws CodebookError "<path>:<line>: <what>" for a wrong magic line or version, a bad header, a row with
  // the wrong number of values or a non-finite value, a truncated file or trailing content.
  static Codebook load(const std::string& path);

  static constexpr const char* kMagic = "gpipm_codebook";
  static constexpr int kFormatVersion = 1;

 private:
  Eigen::MatrixXf centres_;  // words x dimension
};

}  // namespace gpipm::perception
