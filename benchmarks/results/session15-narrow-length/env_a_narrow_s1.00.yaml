name: env_a_narrow_s1.00
description: Env. a's narrow half with x scaled by 1.00 (benchmarks/narrow_length.py)
time_limit: 60.0
bounds: [-7.0, -3.0, 7.0, 3.0]
walls:
- [-7.0, -3.0, -2.0, -3.0]
- [-7.0, -3.0, -7.0, 3.0]
- [-7.0, 3.0, -2.0, 3.0]
- [-2.0, 3.0, -2.0, 0.9]
- [-2.0, -0.9, -2.0, -3.0]
- [-2.0, 0.9, 2.0, 0.9]
- [-2.0, -0.9, 2.0, -0.9]
- [2.0, 0.9, 2.0, 3.0]
- [2.0, 3.0, 7.0, 3.0]
- [7.0, 3.0, 7.0, -3.0]
- [7.0, -3.0, 2.0, -3.0]
- [2.0, -3.0, 2.0, -0.9]
random_obstacles:
- count: 3
  size: [0.15, 0.3]
  region: [-1.6, -0.3, 1.6, 0.3]
  clearance: 0.6
  wall_clearance: 0.4
robots:
  placement: groups
  groups:
  - count: 3
    start_region: [-6.5, -2.5, -3.0, 2.5]
    goal_region: [3.0, -2.5, 6.5, 2.5]
  - count: 3
    start_region: [3.0, -2.5, 6.5, 2.5]
    goal_region: [-6.5, -2.5, -3.0, 2.5]
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: random
