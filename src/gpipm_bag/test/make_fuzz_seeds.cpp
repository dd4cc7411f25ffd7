// Writes the fuzzer's seed corpus into DIR: small valid MCAP files (each compression mode, with metadata,
// an attachment and several channels) from which libFuzzer mutates its way into the reader's corners.
#include <sys/stat.h>

#include <cstdio>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  ::mkdir(dir.c_str(), 0755);
  using gpipm::bag::Compression;
  int n = 0;
  for (Compression c : {Compression::none, Compression::zstd, Compression::lz4}) {
    for (std::size_t chunk : {std::size_t{64}, std::size_t{4096}}) {
      gpipm::bag::McapWriterOptions options;
      options.compression = c;
      options.chunk_size = chunk;
      gpipm::bag::McapWriter w(dir + "/seed_" + std::to_string(n++) + ".mcap", options);
      const auto schema = w.add_schema("m::S", "omgidl", std::string("module m { struct S { string a; }; };"));
      const auto a = w.add_channel(schema, "/a", "cdr", {{"k", "v"}});
      const auto b = w.add_channel(0, "/b", "cdr");
      for (std::uint32_t i = 0; i < 20; ++i) {
        std::vector<std::uint8_t> payload(i * 3 % 40, static_cast<std::uint8_t>(i));
        w.write_message(i % 2 ? a : b, i, 100 + i * 7 % 11, 100 + i, payload);
      }
      w.add_metadata("session", {{"host", "seed"}});
      w.add_attachment("launch.yaml", "text/plain", 1, 1, std::vector<std::uint8_t>{'a', ':', ' ', '1'});
      w.close();
    }
  }
  std::printf("wrote %d seed files to %s\n", n, dir.c_str());
  return 0;
}
