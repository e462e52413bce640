#pragma once
// Sensing's occlusion question answered with the physics layer's Bullet ray tests.
#include "physics/physics_world.hpp"
#include "sensing/visibility.hpp"

namespace panelsim::sim {

class PhysicsVisibility : public sensing::Visibility {
 public:
  explicit PhysicsVisibility(const physics::PhysicsWorld& physics) : physics_(physics) {}
  // The arm camera sits inside the hull's bounding box: rays start there, so the vehicle is not an
  // occluder of its own cameras.
  bool blocked(const core::Vec3& from_w, const core::Vec3& to_w) const override { return physics_.rayBlocked(from_w, to_w, {"vehicle"}); }

 private:
  const physics::PhysicsWorld& physics_;
};

}  // namespace panelsim::sim
