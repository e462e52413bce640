#pragma once
// A factor's value as trials.csv writes it ("0.5", "true", "10deg") read as a number, when it is one.
#include <optional>
#include <string>

namespace panelsim::study {

// The value as a number, degrees ("10deg") in radians; nothing for a word ("true", "image").
std::optional<double> numberOf(const std::string& text);

}  // namespace panelsim::study
