#pragma once
// One phase of a procedure as the robot went through it: the step of the paper's flow chart, when
// it started and ended, and whether it succeeded.
#include <string>

namespace panelsim::mission {

struct PhaseRecord {
  std::string task;   // "valve" or "hotstab"
  std::string name;   // the paper's step: "reach_pre_manipulation", "turn_right", ...
  double start = 0.0; // s of simulated time
  double end = 0.0;
  bool ok = true;
  std::string reason;  // why it failed, when it did
};

}  // namespace panelsim::mission
