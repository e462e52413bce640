#include "planning/isolated_runs.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/child_process.hpp"
#include "core/error.hpp"
#include "planning/run_wire.hpp"

namespace panelsim::planning {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

[[noreturn]] void runChild(int first, int count, const RunOne& runOne, int pipe) {
  for (int run = first; run < count; ++run) {
    const Clock::time_point start = Clock::now();
    PlannerRun record;
    try {
      record = runOne(run);
    } catch (const std::exception& e) {
      record = crashedRun(secondsSince(start), std::string("threw: ") + e.what(), 0);
    } catch (...) {
      record = crashedRun(secondsSince(start), "threw an exception that is not a std::exception", 0);
    }
    if (!core::writeAll(pipe, encodeRun(run, record))) ::_exit(1);  // the parent is gone
  }
  ::close(pipe);
  ::_exit(0);
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::runtime_error systemError(const char* call) { return std::runtime_error(std::string(call) + ": " + std::strerror(errno)); }

}  // namespace

std::vector<PlannerRun> runIsolated(int count, const RunOne& runOne, double hangAfter, const RunEvent& event) {
  std::vector<PlannerRun> runs;
  while (static_cast<int>(runs.size()) < count) {
    int fds[2];
    if (::pipe(fds) != 0) throw systemError("pipe");
    std::fflush(nullptr);  // nothing buffered may be written twice, by the child too
    const pid_t pid = ::fork();
    if (pid < 0) throw systemError("fork");
    if (pid == 0) {
      ::close(fds[0]);
      runChild(static_cast<int>(runs.size()), count, runOne, fds[1]);
    }
    ::close(fds[1]);

    Clock::time_point runStart = Clock::now();
    event(static_cast<int>(runs.size()), nullptr);
    std::string buffer;
    bool hung = false;
    try {
      while (true) {
        const double left = hangAfter - secondsSince(runStart);
        if (left <= 0.0) {
          hung = true;
          ::kill(pid, SIGKILL);
          break;
        }
        pollfd readable{fds[0], POLLIN, 0};
        const int ready = ::poll(&readable, 1, static_cast<int>(left * 1000.0) + 1);
        if (ready < 0 && errno != EINTR) throw systemError("poll");
        if (ready <= 0) continue;
        char bytes[65536];
        const ssize_t n = ::read(fds[0], bytes, sizeof bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // the child closed its end: done, or dead
        buffer.append(bytes, static_cast<std::size_t>(n));
        for (auto& [run, record] : takeRuns(buffer)) {
          if (run != static_cast<int>(runs.size())) throw std::runtime_error("benchmark message: run " + std::to_string(run) + " out of order");
          runs.push_back(std::move(record));
          event(run, &runs.back());
          runStart = Clock::now();
          if (static_cast<int>(runs.size()) < count) event(static_cast<int>(runs.size()), nullptr);
        }
      }
    } catch (...) {
      ::kill(pid, SIGKILL);
      waitFor(pid);
      ::close(fds[0]);
      throw;
    }
    const double seconds = secondsSince(runStart);
    ::close(fds[0]);
    const int status = waitFor(pid);
    if (static_cast<int>(runs.size()) == count) break;  // every run arrived
    if (hung) {
      runs.push_back(crashedRun(seconds, "hung: no result within " + core::formatNumber(hangAfter) + " s, killed", SIGKILL));
    } else {
      const std::string why = core::describeExitStatus(status) + (WIFSIGNALED(status) ? "" : " before its run ended");
      runs.push_back(crashedRun(seconds, why, WIFSIGNALED(status) ? WTERMSIG(status) : 0));
    }
    event(static_cast<int>(runs.size()) - 1, &runs.back());
  }
  return runs;
}

}  // namespace panelsim::planning
