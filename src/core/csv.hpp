#pragma once
// CSV fields as RFC 4180 writes them, for every table panelsim writes (trials.csv, runs.csv).
#include <string>

namespace panelsim::core {

// The field as written: quoted (inner quotes doubled) when it holds a comma, a quote or a line
// break; line breaks become spaces, so that a row stays one line.
std::string csvField(const std::string& text);

}  // namespace panelsim::core
