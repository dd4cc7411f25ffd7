#pragma once
// The readers under test take a path, so each harness writes libFuzzer's bytes to a per-process temp file.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace gpipm_fuzz {

// A folder of this process's own, made once (the hand-eye target puts a camera file beside its input).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("gpipm_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes the input to scratch_dir()/name and returns its path.
inline std::string write_input(const char* name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch_dir() / name).string();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return path;
  if (size > 0) std::fwrite(data, 1, size, file);
  std::fclose(file);
  return path;
}

// Runs `read`, letting through only the reader's documented error; any other exception escapes to libFuzzer.
template <class Error, class Read>
void allow(Read&& read) {
  try {
    read();
  } catch (const Error&) {
  }
}

}  // namespace gpipm_fuzz
