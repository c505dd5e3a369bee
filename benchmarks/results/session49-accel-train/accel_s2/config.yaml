name: logmap-comb1-accel
method: logmappaper
scenarios:
- scenario: crowd_walls12
  worlds: 2
- scenario: circle
  worlds: 2
curriculum: null
pretrain:
  expert: orca
  samples: 40000
  epochs: 12
  noise:
  - 0.1
  - 0.3
  keep: arrived
  critic_epochs: 10
  bc_coef: 0.0
  bc_until: null
respawn: true
seed: 2
epochs: 250
steps_per_epoch: 2000
lr_policy: 0.0003
lr_value: 0.001
anneal_lr: false
lr_step_epoch: 60
lr_step_factor: 0.25
gamma: 0.99
lam: 0.95
clip: 0.2
update_epochs: 4
minibatch_size: 500
ent_coef: 0.0
bound_coef: 0.0
max_grad_norm: 0.5
norm_adv: true
target_kl: 0.03
reward_scale: 0.01
progress_distance: euclidean
robot_margin: 0.0
accel_limits:
- 2.0
- 3.0
log_std_init: -0.5
mean_squash: none
std_mode: parameter
channels:
- 8
- 16
- 32
n_frames: 3
frame_stride: 1
goal_frames: 1
workers: 2
backend: local
address: null
threads: 2
device: cpu
bf16: true
eval_every: 20
eval_episodes: 10
eval_scenarios:
- crowd
- circle
eval_sampled: false
checkpoint_every: 1
