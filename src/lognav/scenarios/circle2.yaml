# Test Env. c (paper Fig. 5c): 20 robots on a circle of radius [4, 6] m, 16 random obstacles; antipodal
# goals. Counts and radii from the paper; obstacle sizes ours.
name: circle2
description: "test c: 20 robots on a circle of radius [4, 6] m swap through 16 random obstacles"
time_limit: 60.0
bounds: [-7.0, -7.0, 7.0, 7.0]
random_obstacles:
  - count: 16
    size: [0.2, 0.5]
    region: [-3.2, -3.2, 3.2, 3.2]
    clearance: 0.5
robots:
  placement: circle
  count: 20
  center: [0.0, 0.0]
  radius: [4.0, 6.0]
  angle_jitter: 0.03
  min_separation: 0.8
  obstacle_clearance: 0.2
  heading: toward_goal
  heading_noise: 0.5
