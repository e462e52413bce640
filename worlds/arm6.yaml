# The tank with another arm: the 6-DOF test arm of robots/arm6.urdf (the ARM5E with a two-axis
# wrist, written by scripts/make_models.py). What a world for another arm starts from: its chain's
# link names and where the gripper marker is glued; every per-joint key (torque limits and
# constants, encoder offsets, the preferred posture) defaults for this arm (worlds/README.md,
# "Another arm"). It gives no task postures, so `panelsim info` and `panelsim check --trajectory`
# work on it and `run`, `plan` and `bench-planners` ask for them: arm6_tasks.yaml gives them.
name: arm6
arm:
  urdf: robots/arm6.urdf
  base_link: arm_base
  tip_link: tool
markers:
  # The plate on the upper jaw, as on the ARM5E (its jaws are the ARM5E's).
  gripper: {attached_to: jaw_upper, pose: {xyz: [0.0065, 0, 0.06], rpy: [0, 90deg, 0]}}
