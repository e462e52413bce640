# The currents question as an edge: the harbour's docked vehicle under a Gauss–Markov current of
# mean speed 0–1 m/s (gust sigma 0.05, 0.15 or 0.25 m/s, cycled), both tasks, visual kinematic
# controller on. scripts/run_shipped_edges.sh searches the mean speed.
world: ../../../worlds/harbour.yaml
tasks: both
seed: 11
factors:
  current.gauss_markov.speed.max: {fixed: 1.5}
  current.gauss_markov.speed.mean: {uniform: [0, 1.0]}
  current.gauss_markov.speed.sigma: {levels: [0.05, 0.15, 0.25]}
  controller.visual_kinematic_controller: {fixed: true}
