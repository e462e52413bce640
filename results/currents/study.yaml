# The docked vehicle of the harbour world under a current of mean speed 0–1 m/s with
# Gauss–Markov gusts (the speed's stationary sigma 0.05, 0.15 or 0.25 m/s, correlation time 5 s)
# and the harbour's slow tidal swing; both tasks, visual kinematic controller on. A grid: four
# trials of every (mean, sigma), twelve per mean speed.
world: ../../worlds/harbour.yaml
tasks: both
trials: 72
seed: 11
factors:
  current.gauss_markov.speed.max: {fixed: 1.5}
  current.gauss_markov.speed.mean: {levels: [0, 0.2, 0.4, 0.6, 0.8, 1.0]}
  current.gauss_markov.speed.sigma: {levels: [0.05, 0.15, 0.25]}
