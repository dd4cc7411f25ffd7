// The MCAP writer's throughput for 640x480 x/y/z/rgb clouds (4.9 MB, compressible like real ones) with each
// compression mode, beside a plain fwrite of the same bytes to the same file system, and the file size ratio.
//   mcap_write_bench [--messages N] [--dir DIR]     (default 200 messages in /tmp)
#include <gpipm_bag/mcap_reader.hpp>
#include <gpipm_bag/mcap_writer.hpp>

#include <unistd.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace gpipm::bag;

namespace {

// A smooth surface with a little noise, laid out as PCL's x y z rgb floats.
std::vector<std::uint8_t> cloud_payload(std::size_t size, std::uint32_t seed) {
  std::vector<float> points(size / sizeof(float));
  std::uint32_t state = seed + 7;
  for (std::size_t i = 0; i + 3 < points.size(); i += 4) {
    state = state * 1664525u + 1013904223u;
    const float noise = static_cast<float>(state >> 24) * 1e-4f;
    const std::size_t index = i / 4;
    const float u = static_cast<float>(index % 640) / 640.0f;
    const float v = static_cast<float>(index / 640) / 480.0f;
    points[i] = u - 0.5f;
    points[i + 1] = v - 0.5f;
    points[i + 2] = 1.0f + 0.1f * std::sin(6.0f * u) + noise;
    points[i + 3] = static_cast<float>((index * 7) % 256);
  }
  std::vector<std::uint8_t> bytes(size, 0);
  std::memcpy(bytes.data(), points.data(), points.size() * sizeof(float));
  return bytes;
}


double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  int message_count = 200;
  std::string dir = "/tmp";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--messages") message_count = std::atoi(argv[i + 1]);
    else if (a == "--dir") dir = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: mcap_write_bench [--messages N] [--dir DIR]\n");
      return 2;
    }
  }
  if (message_count < 1) {
    std::fprintf(stderr, "mcap_write_bench: --messages must be at least 1\n");
    return 2;
  }
  const std::size_t message_size = 4'915'200;
  std::vector<std::vector<std::uint8_t>> clouds;
  for (int i = 0; i < 4; ++i) clouds.push_back(cloud_payload(message_size, static_cast<std::uint32_t>(i)));
  const double megabytes = static_cast<double>(message_size) * message_count / 1e6;
  const std::string path = dir + "/mcap_write_bench_" + std::to_string(getpid()) + ".mcap";
  try {
    // Both sides end with fdatasync, so the figures are what reached the disk, not the page cache (whose
    // state otherwise swings a plain write between 0.9 and 5 GB/s here); each is the best of 3 rounds.
    const int rounds = 3;
    double plain_mb_s = 0;
    for (int round = 0; round < rounds; ++round) {
      std::remove(path.c_str());
      const auto start = std::chrono::steady_clock::now();
      std::FILE* file = std::fopen(path.c_str(), "wb");
      if (file == nullptr) throw std::runtime_error("cannot write " + path);
      for (int i = 0; i < message_count; ++i)
        if (std::fwrite(clouds[i % 4].data(), 1, message_size, file) != message_size) throw std::runtime_error("short write");
      std::fflush(file);
      ::fdatasync(fileno(file));
      std::fclose(file);
      plain_mb_s = std::max(plain_mb_s, megabytes / seconds_since(start));
    }
    std::printf("plain fwrite + fdatasync %8.0f MB/s\n", plain_mb_s);
    for (Compression compression : {Compression::none, Compression::zstd, Compression::lz4}) {
      McapWriterOptions options;
      options.compression = compression;
      double mb_s = 0;
      for (int round = 0; round < rounds; ++round) {
        std::remove(path.c_str());
        const auto start = std::chrono::steady_clock::now();
        {
          McapWriter writer(path, options);
          const std::uint16_t channel = writer.add_channel(0, "/cloud", "cdr");
          for (int i = 0; i < message_count; ++i)
            writer.write_message(channel, static_cast<std::uint32_t>(i), static_cast<std::uint64_t>(i), 0, clouds[i % 4]);
          writer.close();
        }
        const int fd = ::open(path.c_str(), O_WRONLY);
        if (fd >= 0) {
          ::fdatasync(fd);
          ::close(fd);
        }
        mb_s = std::max(mb_s, megabytes / seconds_since(start));
      }
      McapReader reader(path);
      if (reader.statistics().message_count != static_cast<std::uint64_t>(message_count))
        throw std::runtime_error("message count mismatch");
      std::printf("McapWriter %-4s + fdatasync %6.0f MB/s  (%.2fx the plain write's time), file size ratio %.2f\n",
                  compression == Compression::none ? "none" : std::string(compression_name(compression)).c_str(), mb_s,
                  plain_mb_s / mb_s, static_cast<double>(reader.file_size()) / 1e6 / megabytes);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcap_write_bench: %s\n", e.what());
    std::remove(path.c_str());
    return 1;
  }
  std::remove(path.c_str());
  std::printf("targets: >= 150 MB/s with zstd; uncompressed at most 1.5x the plain write's time\n");
  return 0;
}
