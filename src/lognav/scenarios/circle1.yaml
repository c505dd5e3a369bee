# Test Env. b (paper Fig. 5b): 15 robots on a circle of radius [5, 7] m, 8 random obstacles; each goal is
# antipodal (the start-goal line crosses the centre). Counts and radii from the paper; obstacle sizes ours.
name: circle1
description: "test b: 15 robots on a circle of radius [5, 7] m swap through 8 random obstacles"
time_limit: 70.0
bounds: [-8.0, -8.0, 8.0, 8.0]
random_obstacles:
  - count: 8
    size: [0.2, 0.5]
    region: [-3.5, -3.5, 3.5, 3.5]
    clearance: 0.6
robots:
  placement: circle
  count: 15
  center: [0.0, 0.0]
  radius: [5.0, 7.0]
  angle_jitter: 0.05
  min_separation: 0.8
  obstacle_clearance: 0.2
  heading: toward_goal
  heading_noise: 0.5
