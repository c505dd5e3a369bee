# logmap on Comb2 (crowd_walls + narrow, two-stage curriculum; crowd_walls: the crowd with 3 random wall pieces, session 6).
# Every method uses the same training choices (the paper's fairness rule); Table I values are the
# defaults of lognav.train.config.TrainConfig, listed here so the file describes the whole run.
name: logmap-comb2
method: logmappaper   # session 47: the paper group's warp (sessions 44-46); serves Table II row logmap
scenarios:
  - {scenario: crowd_walls, worlds: 1}   # crowd + 3 random wall pieces (session 6)
  - {scenario: narrow, worlds: 3}         # session 19: 3 of the 4 worlds are the channel (69 % of robot-steps)
curriculum:                 # stage 1: near goals; stage 2 (from switch_epoch): the full scenarios
  switch_epoch: 60
  early:
    - {scenario: crowd_near, worlds: 1}
    - {scenario: narrow_near, worlds: 3}
respawn: true
pretrain: {samples: 40000, epochs: 12, critic_epochs: 10}   # ORCA imitation warm start, then 10 critic-only epochs
seed: 0
epochs: 250   # session 7: 150 -> 250 (benchmarks/results/session7-trials/)
steps_per_epoch: 2000
lr_policy: 0.0003
lr_value: 0.001
lr_step_epoch: 60   # session 11: policy learning rate x0.25 from epoch 60 (the critic's unchanged)
lr_step_factor: 0.25
gamma: 0.99
lam: 0.95
clip: 0.2
update_epochs: 4
minibatch_size: 500
ent_coef: 0.0
max_grad_norm: 0.5
norm_adv: true
target_kl: 0.03
reward_scale: 0.01
log_std_init: -0.5
channels: [8, 16, 32]
n_frames: 3
workers: 2
backend: local
threads: 2
bf16: true
eval_every: 20
eval_episodes: 10
eval_scenarios: [crowd, narrow]
