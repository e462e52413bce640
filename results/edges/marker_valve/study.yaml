# The marker-placement error the valve tolerates (issue 16): the valve's marker glued off its
# drawing across its plate (its own x, 0–40 mm), which the robot does not know (it believes the
# drawn marker-to-valve transform), so it locates the valve off by that much; the visual kinematic
# controller on, the valve in the tank. results/prior_knowledge/valve_marker samples the same
# error on a grid.
world: ../../../worlds/tank.yaml
tasks: valve
seed: 13
factors:
  deviations.markers.valve_marker.pose.xyz.0: {uniform: [0, 0.04]}
