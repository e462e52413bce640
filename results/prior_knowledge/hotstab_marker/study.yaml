# Prior knowledge (results/prior_knowledge/summary.md): the hot-stab's marker glued off its drawing,
# 0–20 mm across its plate (its own x) and turned 0–6° in its plane (about its z), with
# the visual kinematic controller on and off; the hot-stab in the tank. The robot believes the drawn
# marker-to-socket transform, so it locates the socket off by the placement error.
world: ../../../worlds/tank.yaml
tasks: hotstab
trials: 24
seed: 12
factors:
  deviations.markers.hotstab_marker.pose.xyz.0: {levels: [0, 0.005, 0.01, 0.02]}
  deviations.markers.hotstab_marker.pose.rpy.2: {levels: [0, 3deg, 6deg]}
  controller.visual_kinematic_controller: {levels: [true, false]}
