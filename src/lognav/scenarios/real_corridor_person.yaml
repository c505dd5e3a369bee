# Real-world set (paper Fig. 10b), in simulation: as real_corridor, with a person walking through the
# corridor from right to left.
name: real_corridor_person
description: "real-world set: 2 robots swap through a 1.2 m corridor while a person walks through it"
time_limit: 50.0
pedestrians:
  - {radius: 0.25, waypoints: [[4.2, 1.2], [1.0, 0.1], [-1.0, 0.1], [-4.2, -1.2]], speed: 0.5, appear_at: 1.0}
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
