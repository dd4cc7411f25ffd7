#pragma once

#include <stdexcept>
#include <string>

namespace gpipm::learning {

// Base of every error this library throws; the message names what went wrong and where.
class LearningError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Unusable input data: empty sets, NaN/inf features, labels out of range, dimension mismatches, ...
class DataError : public LearningError {
 public:
  using LearningError::LearningError;
};

// A file that cannot be read or parsed (data sets and model files).
class FileFormatError : public LearningError {
 public:
  using LearningError::LearningError;
};

// A numerical procedure (Newton mode search, Cholesky factorisation, optimiser) that failed.
class NumericalError : public LearningError {
 public:
  using LearningError::LearningError;
};

}  // namespace gpipm::learning
