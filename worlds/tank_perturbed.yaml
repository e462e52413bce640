# The tank with the base perturbed, as in the paper's tank trials where the vehicle was pushed by
# hand: the vehicle hangs on its dock and a scripted wrench rocks it.
name: tank_perturbed
vehicle:
  mode: docked
perturbation:
  kind: wrench
  sinusoids:
    - {axis: x, amplitude: 40.0, period: 6.0}
    - {axis: y, amplitude: 30.0, period: 9.0, phase: 1.0}
    - {axis: yaw, amplitude: 8.0, period: 7.0, phase: 0.5}
