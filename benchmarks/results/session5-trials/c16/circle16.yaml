# Training scenario (paper Fig. 3b): robots on a circle swap to antipodal goals through random obstacles.
# Session-5 trial: 16 robots, 12 obstacles (the shipped training circle has 12 and 10).
name: circle16
description: "trial: 16 robots on a circle of radius [4, 6] m swap through 12 random obstacles"
time_limit: 60.0
bounds: [-7.0, -7.0, 7.0, 7.0]
random_obstacles:
  - count: 12
    size: [0.2, 0.5]
    region: [-3.0, -3.0, 3.0, 3.0]
    clearance: 0.6
robots:
  placement: circle
  count: 16
  center: [0.0, 0.0]
  radius: [4.0, 6.0]
  angle_jitter: 0.05
  min_separation: 0.8
  obstacle_clearance: 0.2
  heading: toward_goal
  heading_noise: 0.5
