#pragma once
// The three plain structs that cross layer boundaries (../shared/DESIGN.md's diagram):
//
//   physics ──TrueState──► sensing ──Measurements──► control / mission ──Commands──► physics
//
// They live in the model layer, below all of them, because the layers that exchange them may not
// include each other (sensing may not include physics, control may not include sensing). No
// Bullet, OpenCV, FCL or OMPL type appears here. Control and mission never see TrueState: the
// sim layer hands them Measurements only; the referee (sim) judges outcomes from TrueState.
#include <cmath>
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "model/arm_model.hpp"

namespace panelsim::model {

using Twist = Eigen::Matrix<double, 6, 1>;  // linear (m/s) then angular (rad/s), world frame

enum class GraspTarget { None, Valve, HotStab };

// The truth, as the physics world knows it after a step.
struct TrueState {
  double time = 0.0;  // s of simulated time
  core::Pose wMa = core::Pose::Identity();  // vehicle
  Twist vehicleTwist = Twist::Zero();
  core::Vec3 baseDisplacement = core::Vec3::Zero();  // vehicle position minus its rest position (m)
  core::Vec3 currentVelocity = core::Vec3::Zero();   // water velocity at the vehicle (m/s, world)
  JointVector q, qdot, torque;                       // arm joints (rad, rad/s, N·m)
  double jaw = 0.0, jawVelocity = 0.0, jawTorque = 0.0;
  std::vector<core::Pose> wMl;                       // every arm link, indexed like ArmModel::links
  core::Pose wMp = core::Pose::Identity();           // panel
  double valveAngle = 0.0, valveVelocity = 0.0;      // rad from closed
  core::Pose wMh = core::Pose::Identity();           // hot-stab connector (its object frame)
  double connectorDepth = 0.0;                       // m inserted; insertionLength when seated
  bool connectorSeated = true;
  GraspTarget grasp = GraspTarget::None;
  bool armPanelContact = false;                      // an arm link on the panel or socket, or a link other than the gripper's on a device
  std::string contactDescription;                    // e.g. "part3–panel", when armPanelContact
  core::Vec3 contactPoint = core::Vec3::Zero();      // where they touch (world), when armPanelContact
  std::string fault;                                 // numerical failure (a NaN, divergence); empty when sound
};

// One marker seen in one camera frame.
struct MarkerDetection {
  std::string marker;                 // name in the world file
  int id = 0;
  core::Pose cMm = core::Pose::Identity();  // camera M marker (the chosen IPPE solution)
  double reprojectionError = 0.0;     // px
  // The other solution of the planar ambiguity (IPPE gives two), kept for whoever can judge it
  // better (e.g. against a kinematic prediction); its error is infinite when there was none.
  core::Pose cMmAlternative = core::Pose::Identity();
  double alternativeReprojectionError = HUGE_VAL;
  double viewAngle = 0.0;             // rad between the marker normal and the line of sight
};

// What the robot's sensors say at one control tick.
struct Measurements {
  double time = 0.0;
  JointVector encoders;               // rad: truth + offset + drift + noise, quantised
  double jawEncoder = 0.0;
  JointVector currents;               // A: joint torque / torque constant
  double jawCurrent = 0.0;
  bool newFrame = false;              // a camera frame was processed at this tick
  std::string camera;                 // which camera the detections come from
  std::vector<MarkerDetection> detections;  // of the new frame (empty without one)
};

// What the robot's controllers ask of the actuators at one control tick.
struct Commands {
  JointVector jointVelocity;  // rad/s per arm joint (velocity motors with torque limits)
  double gripper = 0.0;       // 0 closed … 1 fully open
};

}  // namespace panelsim::model
