# worlds/arm6_tasks.yaml with tank_obstacle.yaml's protective bar below the valve: the detour
# problem of `panelsim bench-planners worlds/arm6_tasks.yaml --hard-world worlds/arm6_obstacle.yaml`.
name: arm6_obstacle
arm:
  urdf: robots/arm6.urdf
  base_link: arm_base
  tip_link: tool
markers:
  gripper: {attached_to: jaw_upper, pose: {xyz: [0.0065, 0, 0.06], rpy: [0, 90deg, 0]}}
tasks:
  valve: {initial_posture: [0, 1.0, 1.4, 0, 0, 0, 0]}
  hotstab: {initial_posture: [0, 0.55, 1.3, 0, 0, 0, 0]}
panel:
  obstacles:
    - name: protective_bar
      mesh: ../meshes/protective_bar.obj
      pose: {xyz: [0.15, -0.25, 0.2]}
