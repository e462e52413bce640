// Violation: the mission includes a sim header other than the RobotPort interface.
#include "sim/simulation.hpp"
