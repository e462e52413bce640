# The valve behind a protective cage: a front plate 14-22 cm in front of the valve's object origin,
# across its approach, with a square window of 10-13 cm the arm must reach through, and four
# walls back to the panel. The panel sits within ±2 cm and ±3° of where worlds/tank.yaml puts it.
# `panelsim bench-planners --family planners/families/cage.yaml` (format: planners/README.md).
name: cage
problems: [valve_pre_manipulation]
panel_pose:
  x: [-0.02, 0.02]
  y: [-0.02, 0.02]
  yaw: [-0.05, 0.05]
clutter:
  - kind: cage
    around: valve
    opening: [0.10, 0.13]
    depth: [0.14, 0.22]
    size: 0.3
    wall: 0.01
    back: 0.05
