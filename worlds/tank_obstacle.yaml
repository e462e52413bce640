# The tank with a protective bar bolted across the panel below the valve, 20 cm in front of the
# board: it blocks the straight way from the valve task's initial posture to the valve, so every
# approach must detour around it (the hard problem of `panelsim bench-planners`). Planning and
# collision checks see it; it is plain geometry, with no other role in a trial.
name: tank_obstacle
panel:
  obstacles:
    - name: protective_bar
      mesh: ../meshes/protective_bar.obj
      pose: {xyz: [0.15, -0.25, 0.2]}
