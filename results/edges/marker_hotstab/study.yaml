# The marker-placement error the hot-stab tolerates (issue 16): the hot-stab's marker glued off its
# drawing across its plate (its own x, 0–40 mm), unknown to the robot (it believes the drawn
# marker-to-connector transform); the visual kinematic controller on, the tank, the socket as the
# capture rule every other shipped study uses (results/socket measures the socket as geometry).
world: ../../../worlds/tank.yaml
tasks: hotstab
seed: 17
factors:
  deviations.markers.hotstab_marker.pose.xyz.0: {uniform: [0, 0.04]}
