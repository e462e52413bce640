// A model header that pulls in the deviations: allowed for model itself, not for what includes it
// on the robot's side.
#include "model/deviations.hpp"
