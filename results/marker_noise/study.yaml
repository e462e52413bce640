# Marker images in `image` mode (rendered and detected with OpenCV ArUco) under sensor noise and
# turbid water: the read noise of the camera (grey levels, default 2) and the turbidity (scales
# attenuation, backscatter and forward scatter; 1 default, 3 murky); valve task in the tank.
world: ../../worlds/tank.yaml
tasks: valve
trials: 80
seed: 13
factors:
  vision.mode: {fixed: image}
  vision.imaging.read_noise: {uniform: [0, 40]}
  vision.water.turbidity: {uniform: [0, 5]}
