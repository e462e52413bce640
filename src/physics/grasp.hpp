#pragma once
// Grasping. When both jaws touch an object inside its grasp zone while the gripper is commanded
// to close and its motor presses closed (at least physics.grasp_min_torque), the object is held:
// a fixed constraint is made between the palm and the object at their relative pose of that
// moment, bounded by physics.grasp_max_force (beyond it the object gives in the jaws, and springs
// back when the load drops). It is released as soon as the gripper is commanded to open from
// where the jaws are: the grip lasts only while they squeeze. The jaws keep their contacts with
// the held object, so they stay where they closed on it; jaws that close on nothing close fully.
#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>

#include "model/messages.hpp"
#include "physics/device_body.hpp"
#include "physics/vehicle_arm.hpp"

namespace panelsim::physics {

class Grasp {
 public:
  Grasp(VehicleArm& arm, btMultiBodyDynamicsWorld& dynamics, const model::PhysicsSpec& physics, double dt);
  ~Grasp();
  Grasp(const Grasp&) = delete;
  Grasp& operator=(const Grasp&) = delete;

  // An object the jaws may hold; `zone` is in its object frame.
  void addObject(model::GraspTarget target, DeviceBody& device, const Eigen::AlignedBox3d& zone);
  // After each step: makes or releases the hold.
  void update();
  model::GraspTarget held() const { return held_; }

 private:
  struct Object {
    model::GraspTarget target;
    DeviceBody* device;
    Eigen::AlignedBox3d zone;
  };
  bool jawTouches(const btCollisionObject* jaw, const Object& object) const;
  void hold(const Object& object);
  void release();

  VehicleArm& arm_;
  btMultiBodyDynamicsWorld& dynamics_;
  const model::PhysicsSpec& physics_;
  double dt_;
  std::vector<Object> objects_;
  model::GraspTarget held_ = model::GraspTarget::None;
  std::unique_ptr<btMultiBodyFixedConstraint> constraint_;
};

}  // namespace panelsim::physics
