#include "core/child_process.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

using panelsim::core::describeExitStatus;
using panelsim::core::writeAll;

namespace {

// The waitpid status of a child that runs `body`.
template <class Body>
int statusOfChild(Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit none{0, 0};
    setrlimit(RLIMIT_CORE, &none);
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

}  // namespace

TEST(ChildProcess, DescribesHowAChildEnded) {
  EXPECT_EQ(describeExitStatus(statusOfChild([] { std::abort(); })), "killed by signal 6 (Aborted)");
  EXPECT_EQ(describeExitStatus(statusOfChild([] { ::kill(::getpid(), SIGKILL); })), "killed by signal 9 (Killed)");
  EXPECT_EQ(describeExitStatus(statusOfChild([] { ::_exit(3); })), "exited with status 3");
  EXPECT_EQ(describeExitStatus(statusOfChild([] {})), "exited with status 0");
}

TEST(ChildProcess, WritesAllOfMoreThanAPipeHolds) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string data(1 << 20, 'x');  // a pipe holds 64 KiB: the writer must wait for the reader
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::_exit(writeAll(fds[1], data) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string got;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) got.append(buffer, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_EQ(describeExitStatus(status), "exited with status 0");
  EXPECT_EQ(got, data);
}

TEST(ChildProcess, AWriteNobodyReadsFails) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  const auto previous = std::signal(SIGPIPE, SIG_IGN);  // else the signal ends the test
  EXPECT_FALSE(writeAll(fds[1], "lost"));
  std::signal(SIGPIPE, previous);
  ::close(fds[1]);
}
