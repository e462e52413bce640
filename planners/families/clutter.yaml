# Both tasks' approaches on a cluttered panel: one to three bars across the board on standoffs
# (square section) and up to two boxes standing on it, placed uniformly over the board around the
# devices; the panel within ±2 cm and ±3° of worlds/tank.yaml's. Draws whose goal or start
# collides are rejected and redrawn (summary.md counts them).
# `panelsim bench-planners --family planners/families/clutter.yaml` (format: planners/README.md).
name: clutter
problems: [valve_pre_manipulation, hotstab_pre_manipulation]
panel_pose:
  x: [-0.02, 0.02]
  y: [-0.02, 0.02]
  yaw: [-0.05, 0.05]
clutter:
  - kind: bar
    count: [2, 4]
    x: [-0.25, 0.3]
    y: [-0.3, -0.05]
    length: [0.2, 0.4]
    thickness: 0.03
    standoff: [0.15, 0.35]
    angle: [-0.5, 0.5]
  - kind: box
    count: [0, 2]
    x: [-0.3, 0.3]
    y: [-0.4, 0.1]
    width: [0.05, 0.15]
    height: [0.05, 0.15]
    depth: [0.05, 0.2]
    yaw: [-0.5, 0.5]
