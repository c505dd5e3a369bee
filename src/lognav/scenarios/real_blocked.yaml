# Real-world set (paper Fig. 9c), in simulation: a wall across the room has two gaps; at t = 2 s a person
# steps into the direct gap and stays, so the robot must take the other one.
name: real_blocked
description: "real-world set: a person blocks the direct gap at t = 2 s; the other gap stays open"
time_limit: 50.0
bounds: [-3.5, -2.0, 3.5, 2.0]
boundary_walls: true
walls:
  - [0.0, -2.0, 0.0, -0.6]     # gap A: y in [-0.6, 0.6] (direct), gap B: y in [1.0, 1.8]
  - [0.0, 0.6, 0.0, 1.0]
  - [0.0, 1.8, 0.0, 2.0]
pedestrians:
  - {radius: 0.3, waypoints: [[0.6, -1.4], [0.0, 0.0]], speed: 0.8, appear_at: 2.0}
robots:
  placement: fixed
  starts: [[-3.0, 0.0, 0.0]]
  goals: [[3.0, 0.0]]
