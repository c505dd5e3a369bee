# Curriculum stage 1 for Comb1 (session 9; the paper's "further target points as the number of epochs
# increases", which it applies to Comb2): the training circle at half the radius, so goals are 4-6 m away
# instead of 8-12 m. Stage 2 is `circle`. 12 robots on a circle of radius [2, 3] m (1.05 m apart at least),
# 5 random obstacles in the central 2.6 m square.
name: circle_near
description: "training stage 1: 12 robots on a circle of radius [2, 3] m swap through 5 random obstacles"
time_limit: 40.0
bounds: [-4.0, -4.0, 4.0, 4.0]
random_obstacles:
  - count: 5
    size: [0.2, 0.4]
    region: [-1.3, -1.3, 1.3, 1.3]
    clearance: 0.6
robots:
  placement: circle
  count: 12
  center: [0.0, 0.0]
  radius: [2.0, 3.0]
  angle_jitter: 0.05
  min_separation: 0.8
  obstacle_clearance: 0.2
  heading: toward_goal
  heading_noise: 0.5
