# Prior knowledge (results/prior_knowledge/summary.md): the arm camera's true focal length 0–5%
# longer than calibrated (both fx and fy), with the visual kinematic controller on and off; both
# tasks in the tank. Poses are solved with the calibrated intrinsics, so every marker is believed
# nearer or farther along its line of sight.
world: ../../../worlds/tank.yaml
tasks: both
trials: 20
seed: 14
factors:
  deviations.cameras.arm_camera.focal: {levels: [0, 0.01, 0.02, 0.035, 0.05]}
  controller.visual_kinematic_controller: {levels: [true, false]}
