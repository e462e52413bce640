# The tank with its panel cluttered: the bars on standoffs and boxes of
# planners/families/clutter.yaml's `clutter:` list, drawn with panel.clutter.seed (a study samples
# it as a factor: results/approach/clutter). The blocks are panel obstacles like
# worlds/tank_obstacle.yaml's bar: the physics' static bodies, the referee's contact failures, and
# the planner's and `panelsim check`'s geometry. A draw may block a waypoint or the start itself:
# bench-planners redraws such a problem, a trial does not (its task fails).
name: tank_clutter
panel:
  clutter: {family: ../planners/families/clutter.yaml, seed: 1}
