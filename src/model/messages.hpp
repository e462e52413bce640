#pragma once
// The plain structs that cross the robot's boundary (../shared/DESIGN.md's diagram):
//
//   physics ──TrueState──► sensing ──Measurements──► control / mission ──Commands──► physics
//
// Measurements and Commands are here; TrueState, which the robot never sees, is in
// model/true_state.hpp, a header control, mission and planning may not include
// (tests/layer_rules.cmake). They live in the model layer, below all of them, because the layers
// that exchange them may not include each other (sensing may not include physics, control may not
// include sensing). No Bullet, OpenCV, FCL or OMPL type appears here.
#include <cmath>
#include <string>
#include <vector>

#include "core/frames.hpp"
#include "model/arm_model.hpp"

namespace panelsim::model {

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
