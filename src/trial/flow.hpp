#pragma once
// The procedure variants a trial can follow, as the world keys each sets: `project` (the world's
// keys as they are) or `paper`, the seed paper's procedure as published (a direct approach, the
// valve stopped by position, no relocation of the socket, the object tracked). `panelsim run
// --flow`, panelsim.run(flow=) and panelsim.Trial(flow=) put them before every other override,
// so that --set and the other options win over them.
#include <string>
#include <vector>

#include "model/world.hpp"

namespace panelsim::trial {

// Anything but project or paper is an InputError naming the key `flow`.
std::vector<model::Override> flowOverrides(const std::string& flow);

}  // namespace panelsim::trial
