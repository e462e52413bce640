#include "study/factor_value.hpp"

#include <cmath>
#include <cstdlib>

namespace panelsim::study {

std::optional<double> numberOf(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  if (*end == '\0') return v;
  if (std::string(end) == "deg") return v * M_PI / 180.0;
  return std::nullopt;
}

}  // namespace panelsim::study
