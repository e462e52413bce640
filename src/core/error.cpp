#include "core/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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
  // The fewest digits that read back the same; but %g writes 80 at one digit as "8e+01", so a
  // number from 1e-4 up to 1e15 takes the digits it needs to be written out ("80", "1500").
  const bool plain = std::abs(value) >= 1e-4 && std::abs(value) < 1e15;
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value && !(plain && std::strchr(buffer, 'e'))) break;
  }
  return buffer;
}

}  // namespace panelsim::core
