// Violation: the robot's side includes the truth's state directly.
#include "model/true_state.hpp"
