#include "core/error.hpp"

#include <cstdio>
#include <cstdlib>

namespace panelsim::core {

std::string SourceLocation::str() const {
  if (file.empty()) return line > 0 ? "line " + std::to_string(line) : "";
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

namespace {
std::string compose(const SourceLocation& where, const std::string& keyPath, const std::string& message) {
  std::string out = where.str();
  if (!keyPath.empty()) out += (out.empty() ? "" : ": ") + keyPath;
  return out.empty() ? message : out + ": " + message;
}
}  // namespace

InputError::InputError(const SourceLocation& where, const std::string& keyPath, const std::string& message)
    : std::runtime_error(compose(where, keyPath, message)), keyPath_(keyPath), reason_(message) {}

std::string formatNumber(double value) {
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace panelsim::core
