name: env_a_narrow_s0.80
description: Env. a's narrow half with x scaled by 0.80 (benchmarks/narrow_length.py)
time_limit: 60.0
bounds: [-5.6, -3.0, 5.6, 3.0]
walls:
- [-5.6, -3.0, -1.6, -3.0]
- [-5.6, -3.0, -5.6, 3.0]
- [-5.6, 3.0, -1.6, 3.0]
- [-1.6, 3.0, -1.6, 0.9]
- [-1.6, -0.9, -1.6, -3.0]
- [-1.6, 0.9, 1.6, 0.9]
- [-1.6, -0.9, 1.6, -0.9]
- [1.6, 0.9, 1.6, 3.0]
- [1.6, 3.0, 5.6, 3.0]
- [5.6, 3.0, 5.6, -3.0]
- [5.6, -3.0, 1.6, -3.0]
- [1.6, -3.0, 1.6, -0.9]
random_obstacles:
- count: 3
  size: [0.15, 0.3]
  region: [-1.28, -0.3, 1.28, 0.3]
  clearance: 0.6
  wall_clearance: 0.4
robots:
  placement: groups
  groups:
  - count: 3
    start_region: [-5.2, -2.5, -2.4, 2.5]
    goal_region: [2.4, -2.5, 5.2, 2.5]
  - count: 3
    start_region: [2.4, -2.5, 5.2, 2.5]
    goal_region: [-5.2, -2.5, -2.4, 2.5]
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: random
