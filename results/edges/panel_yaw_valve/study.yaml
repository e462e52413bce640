# The panel yaw the valve tolerates: the panel yawed about the vertical through its centre
# (−90° is aligned), at the aligned place otherwise (as results/misalignment, its sideways
# offset fixed at the aligned 5 cm); the valve task. scripts/run_shipped_edges.sh searches
# each side of aligned: −90…−60° and −120…−90°.
world: ../../../worlds/tank_misaligned.yaml
tasks: valve
seed: 17
factors:
  panel.pose.rpy.2: {uniform: [-120deg, -60deg]}
  panel.pose.xyz.0: {fixed: 1.07}
  panel.pose.xyz.1: {fixed: 0.05}
  panel.pose.xyz.2: {fixed: -0.9}
