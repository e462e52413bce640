# Does the outcome depend on the physics step? The harbour world (docked vehicle, the world's
# Gauss–Markov current and gusts), both tasks, at half, the default and twice the physics rate
# (Bullet steps of 2, 1 and 0.5 ms; the control, camera and encoder rates unchanged), with the
# hot-stab socket as the capture rule and as geometry (the stiffest contacts of the trial). The
# ranking says whether the rate moves success; the per-level tables whether it moves the errors
# and the insertion force.
world: ../../worlds/harbour.yaml
tasks: both
trials: 72
seed: 43
factors:
  rates.physics_hz: {levels: [500, 1000, 2000]}
  physics.socket: {levels: [capture, contact]}
