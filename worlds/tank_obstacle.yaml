# The tank with a protective bar bolted across the panel below the valve, 20 cm in front of the
# board: it blocks the straight way from the valve task's initial posture to the valve, so every
# approach must detour around it (the hard problem of `panelsim bench-planners`). It is a static
# body of the physics (a link that meets it is stopped, and the referee fails the task with the
# link and the bar: `the arm touched the obstacle protective_bar (part3–protective_bar)`), and the
# planner's and `panelsim check`'s geometry: `--approach direct` runs into it, `planned` goes round
# (results/approach/obstacle).
name: tank_obstacle
panel:
  obstacles:
    - name: protective_bar
      mesh: ../meshes/protective_bar.obj
      pose: {xyz: [0.15, -0.25, 0.2]}
