# Session 49 trial: configs/logmap-comb1.yaml (the shipped config) with the paper simulator's acceleration limits.
# Every method uses the same training choices (the paper's fairness rule); Table I values are the
# defaults of lognav.train.config.TrainConfig, listed here so the file describes the whole run.
name: logmap-comb1-accel
method: logmappaper
scenarios:
  - {scenario: crowd_walls12, worlds: 2}   # crowd_walls with 12 robots (session 23; session 6's walls)
  - {scenario: circle, worlds: 2}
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
eval_scenarios: [crowd, circle]   # best.pt is chosen on the plain crowd and the circle
accel_limits: [2.0, 3.0]   # the trial: img_env's 2 m/s^2 and 3 rad/s^2 in every world of the run
