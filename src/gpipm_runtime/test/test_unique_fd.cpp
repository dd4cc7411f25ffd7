// One owner per descriptor: closed when the owner goes, handed on by a move, and pipes that never leak into
// the processes we start.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <unistd.h>

#include <string>
#include <system_error>

#include "gpipm/testing/descriptors_exhausted.hpp"
#include "gpipm/unique_fd.hpp"

namespace gpipm {
namespace {

bool is_open(int fd) { return ::fcntl(fd, F_GETFD) != -1; }

TEST(UniqueFd, ClosesItsDescriptorWhenItGoes) {
  int fd = -1;
  {
    UniqueFd f(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    fd = f.get();
    ASSERT_TRUE(f);
    EXPECT_TRUE(is_open(fd));
  }
  EXPECT_FALSE(is_open(fd));
}

TEST(UniqueFd, AMoveHandsItOnAndAReleaseKeepsItOpen) {
  UniqueFd a(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  const int fd = a.get();
  UniqueFd b(std::move(a));
  EXPECT_FALSE(a);
  EXPECT_EQ(b.get(), fd);
  UniqueFd c;
  c = std::move(b);
  EXPECT_EQ(c.get(), fd);
  const int released = c.release();
  EXPECT_FALSE(c);
  EXPECT_TRUE(is_open(released));
  ::close(released);
}

TEST(Pipe, BothEndsAreCloseOnExecAndCarryBytes) {
  Pipe p = make_pipe("test", O_NONBLOCK);
  EXPECT_TRUE(::fcntl(p.read.get(), F_GETFD) & FD_CLOEXEC);
  EXPECT_TRUE(::fcntl(p.write.get(), F_GETFD) & FD_CLOEXEC);
  EXPECT_TRUE(::fcntl(p.read.get(), F_GETFL) & O_NONBLOCK);
  ASSERT_EQ(::write(p.write.get(), "x", 1), 1);
  char c = 0;
  EXPECT_EQ(::read(p.read.get(), &c, 1), 1);
  EXPECT_EQ(c, 'x');
}

TEST(Pipe, AFailureNamesWhatItWasForAndTheCall) {
  std::string message;
  try {
    const testing::DescriptorsExhausted none_left;
    make_pipe("signal pipe");
  } catch (const std::system_error& e) {
    message = e.what();
    EXPECT_EQ(e.code().value(), EMFILE);
  }
  EXPECT_NE(message.find("signal pipe"), std::string::npos) << message;
  EXPECT_NE(message.find("pipe2"), std::string::npos) << message;
}

}  // namespace
}  // namespace gpipm
