#ifndef GPIPM_INTERFACES_TEST__TEST_SUPPORT_HPP_
#define GPIPM_INTERFACES_TEST__TEST_SUPPORT_HPP_

// Temporary directories and child processes for the tests that run idlc or the generator.

#include <filesystem>
#include <string>

namespace gpipm_interfaces::test {

// A fresh directory under the system temp dir, removed with everything in it at scope end.
class TempDir {
 public:
  TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Runs `command` through the shell; returns its exit status (-1 if it did not exit normally)
// and stores stdout and stderr in `output`.
int run_command(const std::string& command, std::string& output);

// `text` as one shell word.
std::string shell_quote(const std::string& text);

// Writes `text` to `path`, creating parent directories.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace gpipm_interfaces::test

#endif  // GPIPM_INTERFACES_TEST__TEST_SUPPORT_HPP_
