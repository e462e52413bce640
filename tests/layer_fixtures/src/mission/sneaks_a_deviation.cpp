// Violation: the mission reaches the deviations through another header.
#include "model/harmless_looking.hpp"
