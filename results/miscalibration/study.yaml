# The paper's central claim as a curve: success and end-effector error against an encoder offset
# of 0–10° (the same on every joint), with the visual kinematic controller on and off; both
# tasks in the tank.
#
# The offset appears at 0.5 s (arm.encoders.offset_time): after the controller has calibrated
# bMc on the first detection of the gripper marker (t = 0, with the arm calibrated, as the paper
# assumes) and before the object is located. With offset_time 0 the calibration itself takes in
# the offset (bMc = DK(offset encoders) · cMe⁻¹): the robot's whole believed frame is then off,
# the gripper is matched to the object within that wrong frame, and what fails is the 4-DOF
# arm's reach of a pose that frame asks for; that is another study.
world: ../../worlds/tank.yaml
tasks: both
trials: 140
seed: 7
factors:
  arm.encoders.offset: {levels: [0, 0.5deg, 1deg, 2deg, 4deg, 7deg, 10deg]}
  controller.visual_kinematic_controller: {levels: [true, false]}
  arm.encoders.offset_time: {fixed: 0.5}
