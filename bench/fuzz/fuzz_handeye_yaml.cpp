// libFuzzer target: a hand-eye dataset YAML of any bytes is either read or refused with CalibrationError;
// anything else (crash, sanitizer report, other exception) is a bug. A valid camera.yaml sits beside the input so
// that inputs naming it get past the camera and into the target and the views.
#include <fstream>

#include "fuzz_file.hpp"
#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/handeye_dataset.hpp"

namespace {

const char* const kCamera =
    "image_width: 640\nimage_height: 480\ncamera_name: cam\n"
    "camera_matrix: {rows: 3, cols: 3, data: [500, 0, 320, 0, 500, 240, 0, 0, 1]}\n"
    "distortion_model: plumb_bob\ndistortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n"
    "rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n"
    "projection_matrix: {rows: 3, cols: 4, data: [500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0]}\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool camera_written = [] {
    std::ofstream((gpipm_fuzz::scratch_dir() / "camera.yaml").string()) << kCamera;
    return true;
  }();
  (void)camera_written;
  const std::string path = gpipm_fuzz::write_input("dataset.yaml", data, size);
  gpipm_fuzz::allow<gpipm::calibration::CalibrationError>([&] { gpipm::calibration::read_handeye_yaml(path); });
  return 0;
}
