#pragma once
// A loaded world as Python holds it: the compiled model and what it was loaded from (file and
// overrides), so that run(world, vision=...) can load it again with one more override.
#include <filesystem>
#include <memory>
#include <vector>

#include "model/world.hpp"

namespace panelsim::python {

struct WorldHandle {
  std::filesystem::path file;
  std::vector<model::Override> overrides;
  std::shared_ptr<const model::World> world;
};

// Loads `file` with the overrides. A relative path that does not exist from the current folder
// is taken from the data folder (core/data_dir.hpp), so "worlds/tank.yaml" names the shipped
// world from anywhere; an empty path is worlds/tank.yaml. Bad input throws core::InputError.
WorldHandle loadWorld(const std::filesystem::path& file, const std::vector<model::Override>& overrides);

// The same world loaded again with `extra` after its own overrides (they win).
WorldHandle withOverrides(const WorldHandle& world, const std::vector<model::Override>& extra);

// The robot's model of its arm (as drawn: the world's deviations are the truth's, not the
// robot's), for a servo of the user's own: the tip's pose bMe and its geometric Jacobian in the
// arm base frame (rows: linear, then angular velocity). q must have one value per arm joint (an
// InputError naming `q` otherwise).
core::Pose robotTipPose(const WorldHandle& world, const std::vector<double>& q);
model::Jacobian robotTipJacobian(const WorldHandle& world, const std::vector<double>& q);

}  // namespace panelsim::python
