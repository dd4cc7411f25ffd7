#pragma once

// Thin RAII wrappers over POSIX file descriptors: positional reads for the reader and unbuffered
// writes for the writer, so every chunk reaches the OS (and survives a SIGKILL) as soon as it is
// written. Private to gpipm_bag.

#include <sys/uio.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace gpipm::bag::detail {

class ReadOnlyFile {
 public:
  explicit ReadOnlyFile(const std::string& path);
  ~ReadOnlyFile();
  ReadOnlyFile(const ReadOnlyFile&) = delete;
  ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;

  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  // Reads exactly `size` bytes at `offset`; throws McapError if the file ends first. `what` names
  // the data being read for the message.
  void read_at(std::uint64_t offset, void* out, std::size_t size, const char* what) const;

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

class WriteOnlyFile {
 public:
  // Creates or truncates the file.
  explicit WriteOnlyFile(const std::string& path);
  ~WriteOnlyFile();
  WriteOnlyFile(const WriteOnlyFile&) = delete;
  WriteOnlyFile& operator=(const WriteOnlyFile&) = delete;

  // Writes all the buffers in order (retrying short writes); throws McapError naming `what`.
  void write_all(const iovec* buffers, int count, const char* what);
  void write_all(const void* data, std::size_t size, const char* what);
  void close();
  std::uint64_t position() const { return position_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t position_ = 0;
};

}  // namespace gpipm::bag::detail
