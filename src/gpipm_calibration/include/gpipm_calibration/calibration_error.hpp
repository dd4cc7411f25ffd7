#pragma once
// The one exception type of the calibration library: the message names what failed and where (file, view, key).
#include <stdexcept>
#include <string>

namespace gpipm::calibration {

class CalibrationError : public std::runtime_error {
 public:
  explicit CalibrationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace gpipm::calibration
