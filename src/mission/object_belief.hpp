#pragma once
// Where the robot believed a task's object was (bMo, arm base frame), from a time on: set when it
// locates the object, and at every new estimate while it tracks it (controller.track_object).
// With the truth's bMo beside it, this is how far its scene model was off (replays, reports).
#include <string>

#include "core/frames.hpp"

namespace panelsim::mission {

struct ObjectBelief {
  std::string task;   // "valve" or "hotstab"
  double time = 0.0;  // s of simulated time
  core::Pose bMo = core::Pose::Identity();
};

}  // namespace panelsim::mission
