// libFuzzer target: any byte string given to McapReader either reads or throws McapError; nothing
// else (crash, sanitizer report, other exception) is acceptable. Recover gets the same input.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "gpipm_bag/mcap_error.hpp"
#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/mcap_recover.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/gpipm_bag_fuzz_" + std::to_string(::getpid()) + ".mcap";
  static const std::string recovered = path + ".recovered";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return 0;
  if (size > 0) std::fwrite(data, 1, size, file);
  std::fclose(file);
  try {
    gpipm::bag::McapReaderOptions options;
    options.max_chunk_size = 1 << 24;
    gpipm::bag::McapReader reader(path, options);
    reader.read_messages([](const gpipm::bag::MessageView&) { return true; });
    reader.read_messages([](const gpipm::bag::MessageView&) { return true; }, gpipm::bag::ReadOrder::log_time);
    reader.read_metadata();
    reader.read_attachments();
  } catch (const gpipm::bag::McapError&) {
  }
  try {
    gpipm::bag::recover(path, recovered);
  } catch (const gpipm::bag::McapError&) {
  }
  std::remove(path.c_str());
  std::remove(recovered.c_str());
  return 0;
}
