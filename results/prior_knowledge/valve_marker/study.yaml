# Prior knowledge (results/prior_knowledge/summary.md): the valve's marker glued off its drawing,
# 0–20 mm across its plate (its own x) and turned 0–6° in its plane (about its z), with
# the visual kinematic controller on and off; the valve in the tank. The robot believes the drawn
# marker-to-valve transform, so it locates the valve off by the placement error.
world: ../../../worlds/tank.yaml
tasks: valve
trials: 24
seed: 11
factors:
  deviations.markers.valve_marker.pose.xyz.0: {levels: [0, 0.005, 0.01, 0.02]}
  deviations.markers.valve_marker.pose.rpy.2: {levels: [0, 3deg, 6deg]}
  controller.visual_kinematic_controller: {levels: [true, false]}
