#include "posix_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <vector>

#include "gpipm_bag/mcap_error.hpp"

namespace gpipm::bag::detail {
namespace {

std::string system_error(const std::string& path, const std::string& operation) {
  return path + ": " + operation + ": " + std::strerror(errno);
}

}  // namespace

ReadOnlyFile::ReadOnlyFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw McapError(system_error(path, "cannot open for reading"));
  struct stat info {};
  if (::fstat(fd_, &info) != 0) {
    const std::string message = system_error(path, "cannot stat");
    ::close(fd_);
    throw McapError(message);
  }
  if (S_ISDIR(info.st_mode)) {
    ::close(fd_);
    throw McapError(path + ": is a directory, not a file");
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
}

ReadOnlyFile::~ReadOnlyFile() {
  if (fd_ >= 0) ::close(fd_);
}

void ReadOnlyFile::read_at(std::uint64_t offset, void* out, std::size_t size, const char* what) const {
  if (offset > size_ || size > size_ - offset) {
    throw McapError(path_ + ": offset " + std::to_string(offset) + ": " + what + " needs " + std::to_string(size) +
                    " bytes but the file ends at " + std::to_string(size_) + " (truncated file?)");
  }
  auto* bytes = static_cast<char*>(out);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t got = ::pread(fd_, bytes + done, size - done, static_cast<off_t>(offset + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      throw McapError(system_error(path_, std::string("read of ") + what + " at offset " + std::to_string(offset)));
    }
    if (got == 0) {
      throw McapError(path_ + ": offset " + std::to_string(offset + done) + ": file ended while reading " + what);
    }
    done += static_cast<std::size_t>(got);
  }
}

WriteOnlyFile::WriteOnlyFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw McapError(system_error(path, "cannot create"));
}

WriteOnlyFile::~WriteOnlyFile() {
  if (fd_ >= 0) ::close(fd_);
}

void WriteOnlyFile::write_all(const iovec* buffers, int count, const char* what) {
  if (fd_ < 0) throw McapError(path_ + ": write of " + what + " after the file was closed");
  std::vector<iovec> pending(buffers, buffers + count);
  std::size_t first = 0;
  while (first < pending.size()) {
    if (pending[first].iov_len == 0) {
      ++first;
      continue;
    }
    const int batch = static_cast<int>(std::min<std::size_t>(pending.size() - first, IOV_MAX));
    const ssize_t written = ::writev(fd_, pending.data() + first, batch);
    if (written < 0) {
      if (errno == EINTR) continue;
      throw McapError(system_error(path_, std::string("write of ") + what + " at offset " + std::to_string(position_)));
    }
    position_ += static_cast<std::uint64_t>(written);
    std::size_t left = static_cast<std::size_t>(written);
    while (left > 0 && first < pending.size()) {
      const std::size_t step = std::min(left, pending[first].iov_len);
      pending[first].iov_base = static_cast<char*>(pending[first].iov_base) + step;
      pending[first].iov_len -= step;
      left -= step;
      if (pending[first].iov_len == 0) ++first;
    }
  }
}

void WriteOnlyFile::write_all(const void* data, std::size_t size, const char* what) {
  iovec buffer{const_cast<void*>(data), size};
  write_all(&buffer, 1, what);
}

void WriteOnlyFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw McapError(system_error(path_, "close"));
}

}  // namespace gpipm::bag::detail
