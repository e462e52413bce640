# The default planner set of `panelsim bench-planners` and the planners `panelsim plan --planner`
# knows by name. Each key labels a planner; `planner:` names the OMPL planner when the label is
# another word; every other key is one of the planner's OMPL parameters (its ParamSet name),
# checked against the range the planner declares. Values left out keep OMPL's defaults. Ranges are
# in radians of joint space (the arm's joint-space extent is about 7 rad).
planners:
  RRTConnect: {range: 0.7}
  RRT: {range: 0.7, goal_bias: 0.05}
  RRTstar: {range: 0.7, goal_bias: 0.05}
  InformedRRTstar: {range: 0.7}
  kBITstar: {planner: BITstar, samples_per_batch: 100}  # OMPL names its k-nearest BIT* so
  PRM: {max_nearest_neighbors: 10}
  PRMstar: {}
  LazyPRM: {range: 0.7}
  KPIECE1: {range: 0.7, goal_bias: 0.05}
  BKPIECE1: {range: 0.7}
  LBKPIECE1: {range: 0.7}
  EST: {range: 0.7, goal_bias: 0.05}
  SBL: {range: 0.7}
  FMT: {num_samples: 300}
  STRIDE: {range: 0.7, goal_bias: 0.05}
