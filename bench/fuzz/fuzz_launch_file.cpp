// libFuzzer target: a launch file of any bytes is either planned or refused with LaunchError; anything else
// (crash, sanitizer report, other exception) is a bug. Includes of the file itself must end in a LaunchError too.
#include "fuzz_file.hpp"
#include "gpipm_container/launch_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gpipm_fuzz::write_input("input.launch.yaml", data, size);
  gpipm_fuzz::allow<gpipm::launch::LaunchError>(
      [&] { gpipm::launch::load_launch_file(path, {{"scene", "kitchen"}, {"rate", "30"}}); });
  return 0;
}
