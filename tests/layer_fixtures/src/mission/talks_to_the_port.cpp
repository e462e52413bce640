// Allowed: the mission talks to the robot's port (sim/robot_port.hpp), and to nothing else of sim.
#include "sim/robot_port.hpp"
