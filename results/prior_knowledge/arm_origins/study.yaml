# Prior knowledge (results/prior_knowledge/summary.md): the arm as built, its shoulder and elbow
# joint origins 0–5 mm out along their x from the URDF (the slew link and the upper arm that much
# longer), with the visual kinematic controller on and off; both tasks in the tank.
world: ../../../worlds/tank.yaml
tasks: both
trials: 18
seed: 15
factors:
  deviations.arm.joints.Shoulder.origin.xyz.0: {levels: [0, 0.0025, 0.005]}
  deviations.arm.joints.Elbow.origin.xyz.0: {levels: [0, 0.0025, 0.005]}
  controller.visual_kinematic_controller: {levels: [true, false]}
