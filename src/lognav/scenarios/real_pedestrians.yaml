# Real-world set (paper Fig. 9d), in simulation: two people walk back and forth across the robot's path.
name: real_pedestrians
description: "real-world set: 2 people walk back and forth across the robot's path"
time_limit: 40.0
bounds: [-3.5, -2.0, 3.5, 2.0]
boundary_walls: true
pedestrians:
  - {radius: 0.25, waypoints: [[-0.8, -1.6], [-0.8, 1.6]], speed: 0.6, loop: true}
  - {radius: 0.25, waypoints: [[1.2, 1.6], [1.2, -1.6]], speed: 0.5, loop: true, appear_at: 1.0}
robots:
  placement: fixed
  starts: [[-3.0, 0.0, 0.0]]
  goals: [[3.0, 0.0]]
