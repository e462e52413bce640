# worlds/arm6.yaml with the task postures its arm needs for `run`, `plan` and `bench-planners`:
# the ARM5E's (worlds/README.md) with the two extra wrist joints at 0, where this arm's tool is
# where the ARM5E's is. 7 numbers each: slew, shoulder, elbow, wrist_pitch, wrist_yaw, wrist_roll,
# then the jaw. With it `panelsim run worlds/arm6_tasks.yaml --task valve` opens and closes the
# valve (the hot-stab's unplug does not finish: see worlds/README.md, "Another arm").
name: arm6_tasks
arm:
  urdf: robots/arm6.urdf
  base_link: arm_base
  tip_link: tool
  # The wrist roll's motor as the ARM5E's (15 N·m, 2 N·m/A): the valve's current stop
  # (controller.current_threshold, 2 A) is tuned for it. The URDF gives this joint no effort, so
  # the rule would size it at 3.1 N·m reading 7.5 A, and breakaway alone would read 1.5 A.
  torque_limit: {5: 15}
  torque_constant: {5: 2}
markers:
  gripper: {attached_to: jaw_upper, pose: {xyz: [0.0065, 0, 0.06], rpy: [0, 90deg, 0]}}
tasks:
  valve: {initial_posture: [0, 1.0, 1.4, 0, 0, 0, 0]}
  hotstab: {initial_posture: [0, 0.55, 1.3, 0, 0, 0, 0]}
