# Prior knowledge (results/prior_knowledge/summary.md): the gripper's marker glued off its drawing
# (the mMe the robot uses), 0–20 mm along its x and turned 0–6° in its plane (about its z), with the visual
# kinematic controller on and off; both tasks in the tank. The controller calibrates bMc on this
# marker with the arm at its initial posture, so a constant error is largely calibrated away.
world: ../../../worlds/tank.yaml
tasks: both
trials: 18
seed: 13
factors:
  deviations.markers.gripper.pose.xyz.0: {levels: [0, 0.01, 0.02]}
  deviations.markers.gripper.pose.rpy.2: {levels: [0, 3deg, 6deg]}
  controller.visual_kinematic_controller: {levels: [true, false]}
