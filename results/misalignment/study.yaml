# The panel misaligned with the arm: yawed about the vertical through its centre (−90° is
# aligned, the tank's) and moved sideways (y = 0.05 m is aligned); both tasks. The base world is
# tank_misaligned.yaml for its explicit panel pose, put back at the aligned x and z.
world: ../../worlds/tank_misaligned.yaml
tasks: both
trials: 98
seed: 17
factors:
  panel.pose.rpy.2: {levels: [-120deg, -110deg, -100deg, -90deg, -80deg, -70deg, -60deg]}
  panel.pose.xyz.1: {uniform: [-0.05, 0.15]}
  panel.pose.xyz.0: {fixed: 1.07}
  panel.pose.xyz.2: {fixed: -0.9}
