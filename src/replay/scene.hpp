#pragma once
// The still part of a replay: everything in the world that the page draws and that does not
// change over a trial, as JSON for the page's script. The arm as its kinematic tree (links, joint
// origins and axes, which joint value drives each) with its meshes, so the page poses it from the
// recorded joint values; the vehicle, the panel with its devices and obstacles, each marker with
// its ArUco modules, each camera's mount and intrinsics, and the task waypoints. Meshes are in
// their body frames, vertices quantised to 0.1 mm.
#include <nlohmann/json.hpp>

#include "model/world.hpp"

namespace panelsim::replay {

nlohmann::json sceneJson(const model::World& world);

// A pose as the page reads it: [x, y, z, qx, qy, qz, qw].
nlohmann::json poseJson(const core::Pose& M);

}  // namespace panelsim::replay
