// A child process gets the environment it was given (built before fork, not by putenv in the child), inherits no
// descriptor of ours, and a failure to start it names the process and what failed.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gpipm/testing/descriptors_exhausted.hpp>

#include "gpipm_container/child_process.hpp"

namespace gpipm::launch {
namespace {

// Everything the child writes, until it ends (at most 10 s).
std::vector<std::string> output_of(ChildProcess& child) {
  std::vector<std::string> lines;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{child.output_fd(), POLLIN, 0};
    if (child.output_fd() >= 0) ::poll(&p, 1, 100);
    child.read_output(lines);
    if (child.output_fd() < 0 && child.poll_exit()) break;
  }
  return lines;
}

std::string start_error(std::vector<std::string> argv) {
  try {
    ChildProcess c("probe", std::move(argv));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<started>";
}

TEST(ChildProcess, SeesTheEnvironmentItWasGivenAndOursOtherwise) {
  ::setenv("GPIPM_TEST_INHERITED", "from the parent", 1);
  ::setenv("GPIPM_TEST_REPLACED", "old", 1);
  ChildProcess c("env", {"/bin/sh", "-c", "echo \"$GPIPM_TEST_INHERITED|$GPIPM_TEST_REPLACED|$GPIPM_TEST_ADDED\""},
                 {"GPIPM_TEST_REPLACED=new", "GPIPM_TEST_ADDED=a=b"});
  const auto lines = output_of(c);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "from the parent|new|a=b");
  EXPECT_TRUE(c.exited_cleanly()) << c.describe_exit();
  EXPECT_STREQ(std::getenv("GPIPM_TEST_REPLACED"), "old") << "our own environment is left as it was";
  EXPECT_EQ(std::getenv("GPIPM_TEST_ADDED"), nullptr);
}

TEST(ChildProcess, ExecutablesAreFoundOnThePathOfTheEnvironment) {
  ChildProcess c("path", {"sh", "-c", "echo found"});
  const auto lines = output_of(c);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "found");
}

// Descriptors above stderr this test process holds without close-on-exec (a test runner may pass some on): a
// child inherits these, and only these.
size_t inheritable_descriptors() {
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) {
    const int fd = std::stoi(e.path().filename().string());
    const int flags = ::fcntl(fd, F_GETFD);
    if (fd > STDERR_FILENO && flags >= 0 && !(flags & FD_CLOEXEC)) ++n;
  }
  return n;
}

TEST(ChildProcess, InheritsNoDescriptorOfOursNorOfAnotherChild) {
  ChildProcess first("first", {"/bin/sh", "-c", "sleep 5"});
  const int ours = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const size_t inherited = inheritable_descriptors();
  // ls lists its open descriptors: stdin, stdout, stderr, the inherited ones, and the one it reads the listing by.
  ChildProcess second("second", {"/bin/ls", "/proc/self/fd"});
  const auto lines = output_of(second);
  ::close(ours);
  EXPECT_EQ(lines.size(), 4 + inherited) << "the child holds descriptors not its own";
}

TEST(ChildProcess, AMissingExecutableIsAnErrorNamingTheProcessAndTheExecutable) {
  const std::string e = start_error({"/nonexistent/gpipm_no_such_program"});
  EXPECT_NE(e.find("probe"), std::string::npos) << e;
  EXPECT_NE(e.find("/nonexistent/gpipm_no_such_program"), std::string::npos) << e;
}

TEST(ChildProcess, NoDescriptorLeftIsAnErrorNamingTheCallThatFailed) {
  std::string e;
  {
    const gpipm::testing::DescriptorsExhausted none_left;
    e = start_error({"/bin/true"});
  }
  EXPECT_NE(e.find("probe"), std::string::npos) << e;
  EXPECT_NE(e.find("pipe2"), std::string::npos) << e;
}

}  // namespace
}  // namespace gpipm::launch
