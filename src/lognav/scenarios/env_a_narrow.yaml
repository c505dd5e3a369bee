# Test Env. a, right half (paper Fig. 5a): 6 robots, 3 random obstacles in the channel, goals across it.
# Same geometry as the training `narrow` scenario.
name: env_a_narrow
description: "test a: 6 robots cross a 1.8 m channel with 3 random obstacles between two rooms"
time_limit: 60.0
bounds: [-7.0, -3.0, 7.0, 3.0]
walls:                         # left room x in [-7, -2], channel x in [-2, 2] |y| <= 0.9, right room x in [2, 7]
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
    clearance: 0.6             # between obstacles along the channel: room to weave
    wall_clearance: 0.4        # obstacle-wall gap: a robot can always pass on one side
robots:
  placement: groups
  groups:
    - {count: 3, start_region: [-6.5, -2.5, -3.0, 2.5], goal_region: [3.0, -2.5, 6.5, 2.5]}
    - {count: 3, start_region: [3.0, -2.5, 6.5, 2.5], goal_region: [-6.5, -2.5, -3.0, 2.5]}
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: random
