#pragma once
// What the parent and a child process (fork) share when the child reports through a pipe: the
// study runner's trials and bench-planners' runs each run in a child of their own, so that a crash
// is a recorded result and not the end of the command.
#include <string>

namespace panelsim::core {

// Writes all of `data` to `fd`, through short writes and interrupted calls. False when the file
// refuses it (a pipe whose reader is gone, a full disk).
bool writeAll(int fd, const std::string& data);

// How a child ended, from waitpid's status: "killed by signal 11 (Segmentation fault)" or
// "exited with status 3".
std::string describeExitStatus(int status);

}  // namespace panelsim::core
