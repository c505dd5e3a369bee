name: env_a_narrow_s0.65
description: Env. a's narrow half with x scaled by 0.65 (benchmarks/narrow_length.py)
time_limit: 60.0
bounds: [-4.55, -3.0, 4.55, 3.0]
walls:
- [-4.55, -3.0, -1.3, -3.0]
- [-4.55, -3.0, -4.55, 3.0]
- [-4.55, 3.0, -1.3, 3.0]
- [-1.3, 3.0, -1.3, 0.9]
- [-1.3, -0.9, -1.3, -3.0]
- [-1.3, 0.9, 1.3, 0.9]
- [-1.3, -0.9, 1.3, -0.9]
- [1.3, 0.9, 1.3, 3.0]
- [1.3, 3.0, 4.55, 3.0]
- [4.55, 3.0, 4.55, -3.0]
- [4.55, -3.0, 1.3, -3.0]
- [1.3, -3.0, 1.3, -0.9]
random_obstacles:
- count: 3
  size: [0.15, 0.3]
  region: [-1.04, -0.3, 1.04, 0.3]
  clearance: 0.6
  wall_clearance: 0.4
robots:
  placement: groups
  groups:
  - count: 3
    start_region: [-4.225, -2.5, -1.95, 2.5]
    goal_region: [1.95, -2.5, 4.225, 2.5]
  - count: 3
    start_region: [1.95, -2.5, 4.225, 2.5]
    goal_region: [-4.225, -2.5, -1.95, 2.5]
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: random
