# A synthetic study whose outcome depends on one factor only: the panel's distance decides the
# valve (out of the arm's reach beyond a known value), and three factors that the valve task never
# reads vary beside it (the camera's read noise, which only image mode renders; the hot-stab's
# insertion friction and whether it relocates its socket, which only the hot-stab task uses).
world: world.yaml
tasks: valve
trials: 36
seed: 5
factors:
  panel.pose.xyz.0: {uniform: [1.0, 1.3]}
  vision.imaging.read_noise: {uniform: [0, 40]}
  panel.hotstab.insertion_friction: {uniform: [2, 8]}
  controller.relocate_socket: {choice: [true, false]}
