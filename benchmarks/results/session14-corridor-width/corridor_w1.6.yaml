name: corridor_w1.6
description: Env. e with a 1.6 m wide corridor (benchmarks/corridor_width.py)
time_limit: 50.0
bounds: [-5.0, -2.0, 5.0, 2.0]
walls:
- [-5.0, -2.0, -1.5, -2.0]
- [-5.0, -2.0, -5.0, 2.0]
- [-5.0, 2.0, -1.5, 2.0]
- [-1.5, 2.0, -1.5, 0.8]
- [-1.5, -0.8, -1.5, -2.0]
- [-1.5, 0.8, 1.5, 0.8]
- [-1.5, -0.8, 1.5, -0.8]
- [1.5, 0.8, 1.5, 2.0]
- [1.5, 2.0, 5.0, 2.0]
- [5.0, 2.0, 5.0, -2.0]
- [5.0, -2.0, 1.5, -2.0]
- [1.5, -2.0, 1.5, -0.8]
robots:
  placement: groups
  groups:
  - count: 3
    start_region: [-4.5, -1.5, -2.2, 1.5]
    goal_region: [2.2, -1.5, 4.5, 1.5]
  - count: 3
    start_region: [2.2, -1.5, 4.5, 1.5]
    goal_region: [-4.5, -1.5, -2.2, 1.5]
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: toward_goal
  heading_noise: 0.5
