# Planned against direct approaches (issue 16) in the tank with the protective bar across the
# panel below the valve (worlds/tank_obstacle.yaml): `planned` plans each approach with OMPL on
# the robot's model of the scene, `direct` servoes straight to pre-manipulation and runs into the
# bar, which is a body of the physics and a contact of the referee. Both tasks; only the trial
# seed (sensor noise) varies within an approach. Half the trials each way.
world: ../../../worlds/tank_obstacle.yaml
tasks: both
trials: 48
seed: 16
factors:
  controller.approach: {levels: [planned, direct]}
