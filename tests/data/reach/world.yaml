# The tank with the panel's pose written out, so that a study can move it: a test world whose
# valve succeeds exactly while its manipulation waypoint is within the arm's servoed reach.
# Moving the panel away (panel.pose.xyz.0) takes that waypoint out of reach: `panelsim info`
# says the IK loses it at 1.1424 m, and the Cartesian servo stops reaching it (to its 5 mm
# tolerance) a few millimetres before. Nothing here is random: marker corners are exact (ideal
# vision), the approach is servoed directly (no planner seed) and the sensors have no noise, so
# one trial at a distance tells that distance's outcome, and bisection finds the threshold.
name: tank_reach
panel:
  pose:
    xyz: [1.07, 0.05, -0.9]
    rpy: [90deg, 0, -90deg]
sensors: ideal  # the joint sensors' noise (realistic by default) would move the threshold with the trial's seed
vision:
  mode: ideal
controller:
  approach: direct
