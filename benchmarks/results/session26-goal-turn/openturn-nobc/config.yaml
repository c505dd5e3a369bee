name: openturn-nobc
method: logmap
scenarios:
- scenario: benchmarks/results/session26-goal-turn/open_turn.yaml
  worlds: 2
curriculum: null
pretrain: null
respawn: true
seed: 0
epochs: 80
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
log_std_init: -0.5
channels:
- 8
- 16
- 32
n_frames: 3
frame_stride: 1
workers: 2
backend: local
address: null
threads: 2
device: cpu
bf16: true
eval_every: 10
eval_episodes: 1
eval_scenarios:
- benchmarks/results/session26-goal-turn/goal_turn_probe.yaml
eval_sampled: false
checkpoint_every: 1
