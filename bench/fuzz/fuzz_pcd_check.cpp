// libFuzzer target: check_pcd_file on any bytes either returns (the file is safe to hand to PCL) or throws
// CloudError; anything else (crash, sanitizer report, other exception) is a bug.
#include "fuzz_file.hpp"
#include "gpipm_perception/cloud_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gpipm_fuzz::write_input("input.pcd", data, size);
  gpipm_fuzz::allow<gpipm::perception::CloudError>([&] { gpipm::perception::check_pcd_file(path); });
  return 0;
}
