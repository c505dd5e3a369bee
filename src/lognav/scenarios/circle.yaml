# Training scenario (paper Fig. 3b): robots on a circle swap to antipodal goals through random obstacles.
# Ours: 12 robots, radius [4, 6] m, 10 obstacles in the central 6 m square.
name: circle
description: "training: 12 robots on a circle of radius [4, 6] m swap through 10 random obstacles"
time_limit: 60.0
bounds: [-7.0, -7.0, 7.0, 7.0]
random_obstacles:
  - count: 10
    size: [0.2, 0.5]
    region: [-3.0, -3.0, 3.0, 3.0]
    clearance: 0.6
robots:
  placement: circle
  count: 12
  center: [0.0, 0.0]
  radius: [4.0, 6.0]
  angle_jitter: 0.05
  min_separation: 0.8
  obstacle_clearance: 0.2
  heading: toward_goal
  heading_noise: 0.5
