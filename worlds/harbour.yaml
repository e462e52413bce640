# At sea in a harbour: the vehicle docked to the panel and pushed by a gusty current
# (Gauss–Markov speed and heading) with a slow tidal swing, and the water less clear.
name: harbour
vehicle:
  mode: docked
current:
  model: gauss_markov
  gauss_markov:
    speed: {mean: 0.3, sigma: 0.08, mu: 0.2, min: 0.0, max: 0.8}
    heading: {mean: 1.2, sigma: 0.15, mu: 0.1, min: 0.6, max: 1.8}
  harmonics:
    - {amplitude: 0.05, period: 40.0, heading: 0.0}
vision:
  water: {turbidity: 2.5}
