// libFuzzer target: a component declaration file of any bytes is either loaded or refused with ComponentError;
// anything else (crash, sanitizer report, other exception) is a bug.
#include "fuzz_file.hpp"
#include "gpipm/component_parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gpipm_fuzz::write_input("Component.yaml", data, size);
  gpipm_fuzz::allow<gpipm::ComponentError>([&] { gpipm::load_component_parameters(path); });
  return 0;
}
