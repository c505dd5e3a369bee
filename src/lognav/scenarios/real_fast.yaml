# Real-world set (paper Fig. 9b), in simulation: a box is thrown in front of the robot at t = 3 s
# (it slides 1 m at 2 m/s and stops about 1 m ahead of the robot).
name: real_fast
description: "real-world set: a box lands about 1 m in front of the robot at t = 3 s"
time_limit: 40.0
bounds: [-3.5, -2.0, 3.5, 2.0]
boundary_walls: true
obstacles:
  - {shape: rectangle, center: [-1.0, 1.2], size: [0.5, 0.5], angle: 0.2}
  - {shape: circle, center: [1.6, -1.0], radius: 0.25}
pedestrians:
  - {radius: 0.22, waypoints: [[0.4, -1.3], [0.4, -0.1]], speed: 2.0, appear_at: 3.0}
robots:
  placement: fixed
  starts: [[-3.0, 0.0, 0.0]]
  goals: [[3.0, 0.0]]
