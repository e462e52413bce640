#pragma once
// A Python callable as the robot's arm servo (control::ArmServo): servo(q, target, wrist_roll)
// returns the joint velocities. Trial and run take it as `servo=`.
#include <pybind11/pybind11.h>

#include <memory>

#include "trial_api.hpp"

namespace panelsim::python {

// Null for None. Anything else must be callable (an InputError naming `servo` otherwise).
std::shared_ptr<const control::ArmServo> pythonServo(const pybind11::object& servo);

}  // namespace panelsim::python
