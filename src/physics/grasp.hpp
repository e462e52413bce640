#pragma once
// Grasping. When both jaws touch an object inside its grasp zone while the gripper is commanded
// to close (its target lowered, and below the opening) and its motor presses closed (at least
// physics.grasp_min_torque), the object is held: a ball constraint joins palm and object at the
// jaws' grip point (the midpoint of the two jaws' centres of mass), bounded by
// physics.grasp_max_force, and a torsional spring-damper (grasp_angular_stiffness,
// grasp_angular_damping, at most grasp_max_torque) holds the object's orientation relative to the
// palm as it was at that moment; a load beyond that torque turns the object in the jaws for good
// (the grip slips). So a held connector follows the hand, and a socket can still steer it to its
// axis when the arm holds it a few degrees off. It is released as soon as the gripper is
// commanded to open from where the jaws are: the grip lasts only while they squeeze. While an
// object is held, the jaws do not collide with it (the grip stands for those contacts) and stay
// at the opening they gripped at; the palm still does. Jaws that close on nothing close fully.
#include <memory>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include "model/true_state.hpp"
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
  // Before each step: the grip's torsional spring-damper on a held object and, reacting, the palm.
  void applyGripTorque();
  model::GraspTarget held() const { return held_; }

 private:
  struct Object {
    model::GraspTarget target;
    DeviceBody* device;
    Eigen::AlignedBox3d zone;
  };
  bool jawTouches(const btCollisionObject* jaw, const Object& object) const;
  void hold(const Object& object);
  // Contacts between the jaws and an object, off while it is held.
  void setJawContacts(btCollisionObject& object, bool enabled);
  btTransform wMpalm() const;  // the palm body's frame, world
  void release();

  VehicleArm& arm_;
  btMultiBodyDynamicsWorld& dynamics_;
  const model::PhysicsSpec& physics_;
  double dt_;
  std::vector<Object> objects_;
  model::GraspTarget held_ = model::GraspTarget::None;
  std::unique_ptr<btMultiBodyPoint2Point> constraint_;
  const Object* heldObject_ = nullptr;
  btMatrix3x3 palmRobject_;  // the object's orientation in the palm's frame when it was gripped
  double lastTarget_ = 0.0;  // the jaw target at the last update
  bool closing_ = false;     // the last change of the jaw target was a closing one
};

}  // namespace panelsim::physics
