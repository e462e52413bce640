# The encoder offset (the same on every joint, appearing at 0.5 s, after the controller's
# calibration, as in results/miscalibration) at which the arm without the visual kinematic
# controller drops below 90%: both tasks in the tank.
world: ../../../worlds/tank.yaml
tasks: both
seed: 7
factors:
  arm.encoders.offset: {uniform: [0, 2deg]}
  arm.encoders.offset_time: {fixed: 0.5}
  controller.visual_kinematic_controller: {fixed: false}
