# The hot-stab socket as the capture rule (a probe within 25 mm and 10° of the axis at the mouth is
# put on a joint that guides it in) and as geometry (the probe enters the bell-mouthed bore by
# Bullet contacts with friction, and can stop on the face, wedge on the cone or jam in the bore),
# on the harbour world: docked vehicle, Gauss–Markov current of mean speed 0–0.4 m/s with the
# world's gusts; the hot-stab alone. Half the trials each way.
world: ../../worlds/harbour.yaml
tasks: hotstab
trials: 120
seed: 29
factors:
  physics.socket: {levels: [capture, contact]}
  current.gauss_markov.speed.mean: {uniform: [0, 0.4]}
