# The tank with the panel misaligned: yawed 15° about the vertical and offset 4 cm sideways and
# 3 cm up, so the arm approaches each device off its axis (the paper's "panel misaligned" trials).
name: tank_misaligned
panel:
  pose:
    xyz: [1.09, 0.09, -0.87]
    rpy: [1.5707963267948966, 0.0, -1.3089969389957472]   # yaw -75° instead of -90°: 15° off
