# Curriculum stage 1 of Comb2: the narrow scenario with starts and goals close to the channel mouths
# (a short crossing). Stage 2 is `narrow`.
name: narrow_near
description: "training stage 1: short crossings; 3+3 robots cross a 1.8 m channel with 3 random obstacles between two rooms"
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
    - {count: 3, start_region: [-3.6, -2.0, -2.4, 2.0], goal_region: [2.4, -2.0, 3.6, 2.0]}
    - {count: 3, start_region: [2.4, -2.0, 3.6, 2.0], goal_region: [-3.6, -2.0, -2.4, 2.0]}
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: random
