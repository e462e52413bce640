# A small valve study for the binding tests and bench/python_loop_bench.py: three encoder offsets,
# the visual kinematic controller on.
world: ../../worlds/tank.yaml
tasks: valve
trials: 3
seed: 5
time_limit: 120
factors:
  arm.encoders.offset: {levels: [0, 1deg, 2deg]}
  arm.encoders.offset_time: {fixed: 0.5}
