// libFuzzer target: a parameter file of any bytes is either read (read_parameter_file, load_parameter_file for
// one node) or refused with ParameterFileError; anything else (crash, sanitizer report, other exception) is a bug.
#include "fuzz_file.hpp"
#include "gpipm/parameter_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gpipm_fuzz::write_input("input.params.yaml", data, size);
  gpipm_fuzz::allow<gpipm::ParameterFileError>([&] { gpipm::read_parameter_file(path); });
  gpipm_fuzz::allow<gpipm::ParameterFileError>([&] { gpipm::load_parameter_file(path, "/robot/camera"); });
  return 0;
}
