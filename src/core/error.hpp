#pragma once
// Bad input from a user: a located, one-line error (`worlds/x.yaml:12: panel.valve.friction: must
// be >= 0`). The command that meets one prints it and exits with status 2
// (../shared/DESIGN.md, "Errors"). A developer's own invariants are asserts, not InputErrors.
#include <stdexcept>
#include <string>

namespace panelsim::core {

struct SourceLocation {
  std::string file;  // as the user named it; empty when the input did not come from a file
  int line = 0;      // 1-based; 0 when unknown
  std::string str() const;  // "file:line", "file" or ""
};

class InputError : public std::runtime_error {
 public:
  // what() is "file:line: key.path: message", leaving out the parts that are empty.
  InputError(const SourceLocation& where, const std::string& keyPath, const std::string& message);
  explicit InputError(const std::string& message) : InputError({}, "", message) {}
  const std::string& keyPath() const { return keyPath_; }
  const std::string& reason() const { return reason_; }  // the message without location and key path

 private:
  std::string keyPath_, reason_;
};

// Formats a number for messages: shortest form that reads back the same ("0.1", "1e-06", "nan").
std::string formatNumber(double value);

}  // namespace panelsim::core
