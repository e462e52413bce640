# Is the outcome converged in the constraint solver's iterations? results/physics_rate found the
# valve failing at half the physics rate (500 Hz: the wrist reached its limit before the valve's
# end stop raised its current); single runs then showed it passing there with more iterations of
# Bullet's multibody solver. The harbour world (docked vehicle, the world's current and gusts),
# both tasks, at 500 and 1000 Hz × 10 (the default when this was first run), 20 (the default since)
# and 40 iterations, with the hot-stab
# socket as the capture rule and as geometry; the per-level tables say whether the iterations
# move success, the errors and the insertion force.
world: ../../worlds/harbour.yaml
tasks: both
trials: 96
seed: 47
factors:
  rates.physics_hz: {levels: [500, 1000]}
  physics.solver_iterations: {levels: [10, 20, 40]}
  physics.socket: {levels: [capture, contact]}
