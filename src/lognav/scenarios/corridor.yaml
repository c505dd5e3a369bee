# Test Env. e (paper Fig. 5e): two groups of 3 robots swap sides through a 1.2 m wide, 3 m long corridor
# joining two open rooms. Geometry ours (Atd ~6 m as in Table II).
name: corridor
description: "test e: 2 groups x 3 robots swap rooms through a 1.2 m wide corridor"
time_limit: 50.0
bounds: [-5.0, -2.0, 5.0, 2.0]
walls:                         # left room x in [-5, -1.5], corridor |y| <= 0.6, right room x in [1.5, 5]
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
    - {count: 3, start_region: [-4.5, -1.5, -2.2, 1.5], goal_region: [2.2, -1.5, 4.5, 1.5]}
    - {count: 3, start_region: [2.2, -1.5, 4.5, 1.5], goal_region: [-4.5, -1.5, -2.2, 1.5]}
  min_separation: 0.8
  obstacle_clearance: 0.15
  heading: toward_goal
  heading_noise: 0.5
