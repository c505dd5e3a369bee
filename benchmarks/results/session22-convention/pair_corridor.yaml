name: pair_corridor
description: one robot each way through Env. e's corridor
time_limit: 30.0
bounds: [-5.0, -2.0, 5.0, 2.0]
walls:
- [-5.0, -2.0, -1.5, -2.0]
- [-5.0, -2.0, -5.0, 2.0]
- [-5.0, 2.0, -1.5, 2.0]
- [-1.5, 2.0, -1.5, 0.6]
- [-1.5, -0.6, -1.5, -2.0]
- [-1.5, 0.6, 1.5, 0.6]
- [-1.5, -0.6, 1.5, -0.6]
- [1.5, 0.6, 1.5, 2.0]
- [1.5, 2.0, 5.0, 2.0]
- [5.0, 2.0, 5.0, -2.0]
- [5.0, -2.0, 1.5, -2.0]
- [1.5, -2.0, 1.5, -0.6]
robots:
  placement: groups
  groups:
  - count: 1
    start_region: [-4.0, -0.5, -3.0, 0.5]
    goal_region: [3.0, -0.5, 4.0, 0.5]
  - count: 1
    start_region: [3.0, -0.5, 4.0, 0.5]
    goal_region: [-4.0, -0.5, -3.0, 0.5]
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: toward_goal
  heading_noise: 0.2
