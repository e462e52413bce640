// Violation: planning includes the truth (the world as it really is) instead of the robot model.
#include "model/world.hpp"
