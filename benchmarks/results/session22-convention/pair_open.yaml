name: pair_open
description: two robots swap head on in an empty room (session 22 convention probe)
time_limit: 30.0
bounds: [-5.0, -3.0, 5.0, 3.0]
walls:
- [-5, -3, 5, -3]
- [5, -3, 5, 3]
- [5, 3, -5, 3]
- [-5, 3, -5, -3]
robots:
  placement: groups
  groups:
  - count: 1
    start_region: [-3.0, -0.3, -2.5, 0.3]
    goal_region: [2.5, -0.3, 3.0, 0.3]
  - count: 1
    start_region: [2.5, -0.3, 3.0, 0.3]
    goal_region: [-3.0, -0.3, -2.5, 0.3]
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: toward_goal
  heading_noise: 0.2
