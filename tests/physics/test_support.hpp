#pragma once
// Shared fixtures of the physics tests: worlds built from the shipped files with overrides.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "model/world.hpp"
#include "physics/physics_world.hpp"

namespace panelsim::test {

inline std::filesystem::path sourceDir() { return PANELSIM_SOURCE_DIR; }

inline std::shared_ptr<const model::World> loadWorld(const std::string& file, const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(sourceDir() / "worlds" / file, sourceDir(), overrides);
}

// Commands that hold every joint still with the gripper at `gripper`.
inline model::Commands hold(const model::World& world, double gripper = 0.0) {
  model::Commands c;
  c.jointVelocity = model::JointVector::Zero(world.arm.dof());
  c.gripper = gripper;
  return c;
}

// Steps for `seconds` of simulated time.
inline void run(physics::PhysicsWorld& physics, double seconds) {
  physics.step(static_cast<int>(std::lround(seconds / physics.timeStep())));
}

}  // namespace panelsim::test
