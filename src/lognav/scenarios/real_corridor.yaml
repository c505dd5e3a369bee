# Real-world set (paper Fig. 10a), in simulation: two robots swap sides through a 1.2 m corridor.
name: real_corridor
description: "real-world set: 2 robots swap rooms through a 1.2 m wide corridor"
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
  placement: fixed
  starts: [[-4.0, 0.3, 0.0], [4.0, -0.3, 3.14159]]
  goals: [[4.0, 0.3], [-4.0, -0.3]]
