#pragma once
// The physics layer's one entry point: the truth of a trial, simulated with Bullet (double
// precision, btMultiBodyDynamicsWorld with its multibody constraint solver, a fixed step of
// 1 / rates.physics_hz of simulated time; nothing reads the wall clock).
//
// The scene: the panel and its obstacles (static), the valve on its friction hinge (valve.hpp), the hot-stab
// connector in its socket (hotstab.hpp), the vehicle fixed or on its dock with the arm mounted
// under it (vehicle_arm.hpp), the water current (current.hpp) and the scripted base perturbation
// (perturbation.hpp) acting through the hydrodynamic loads (hydrodynamics.hpp), and grasping
// (grasp.hpp). Other layers see only model::TrueState.
//
// Use, from the sim layer:
//   PhysicsWorld physics(world, trialSeed);
//   physics.placeArm(world->initialArmPosture(task), world->initialJaw(task));  // before stepping only
//   every control tick:  physics.setCommands(commands);  physics.step(stepsPerTick);
//                        const model::TrueState& truth = physics.state();
//   sensing's occlusion: physics.rayBlocked(wFrom, wTo, {"part4_jaw2"})
//
// One PhysicsWorld per trial; it is not thread-safe, but independent worlds may run on separate
// threads at once (they share only the constant model::World). The same world, seed, placement and
// commands give a bit-identical TrueState.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/messages.hpp"
#include "model/true_state.hpp"
#include "model/world.hpp"

namespace panelsim::physics {

class PhysicsWorld {
 public:
  // Builds the scene at rest: the vehicle at its rest pose, the arm at joint zero with the jaws
  // closed, the valve at its initial angle, the connector seated. `trialSeed` seeds the current.
  PhysicsWorld(std::shared_ptr<const model::World> world, std::uint64_t trialSeed);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Teleports the arm to joint values q and jaw opening `jaw`, at rest, and trims the docked
  // vehicle for that posture (its buoyancy carries the arm's net weight). Initialisation only:
  // throws std::logic_error once the world has stepped; after that everything moves by motors.
  void placeArm(const model::JointVector& q, double jaw);

  // The actuator commands, held until the next call: each arm joint's velocity motor servoes to
  // commands.jointVelocity (rad/s, capped at the URDF velocity limit, torque up to
  // arm.torque_limit); the jaw servoes to the opening commands.gripper × arm.jaw_open.
  void setCommands(const model::Commands& commands);

  // Advances `steps` fixed physics steps. After a numerical fault (state().fault not empty) the
  // world no longer moves.
  void step(int steps = 1);
  double timeStep() const;  // s

  // The truth after the last step. Joint torques are the motor torques (measured current =
  // torque / arm.torque_constant).
  const model::TrueState& state() const { return state_; }

  // True when a body lies on the segment from wFrom to wTo (world frame), other than the bodies
  // named in `ignore` (arm link names, "vehicle" (the hull and the links fixed to it), "panel",
  // "valve", "hotstab_connector", "hotstab_socket", an obstacle's name). Hits
  // within 2 mm of wTo are ignored: the target itself sits on a surface.
  bool rayBlocked(const core::Vec3& wFrom, const core::Vec3& wTo, const std::vector<std::string>& ignore = {}) const;

  // Disturbances beyond the world file (tests, fault studies), held until replaced: a torque about
  // the valve stem (N·m, positive opening) and a force on the connector (N, world frame).
  void setValveTorque(double torque);
  void setConnectorForce(const core::Vec3& force);
  // Makes every joint motor limp (a passive arm) or active again.
  void setMotorsEnabled(bool enabled);
  // Kinetic energy of the vehicle and arm plus the potential of the arm links' net weights (J):
  // constant for a passive arm in still water but for the losses.
  double mechanicalEnergy() const;

  // The pairs of arm links, and of a link and the vehicle, that may touch (collision_filter.hpp),
  // named as the planner names its checked pairs ("part4_jaw1–part2", "part3–vehicle"), sorted.
  std::vector<std::string> armPairs() const;
  // The pairs of an arm link and a panel obstacle that may touch ("part3–protective_bar"), sorted.
  std::vector<std::string> obstaclePairs() const;

  const model::World& world() const { return *world_; }

 private:
  struct Scene;
  void stepOnce();
  void publish();

  std::shared_ptr<const model::World> world_;
  std::unique_ptr<Scene> scene_;
  model::TrueState state_;
};

}  // namespace panelsim::physics
