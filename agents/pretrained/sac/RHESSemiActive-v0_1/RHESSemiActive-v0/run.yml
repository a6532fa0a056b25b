env_id: RHESSemiActive-v0
algo: sac
seed: 0
timesteps: 100000
n_envs: 2
env_kwargs: {}
hyperparams:
  policy: MlpPolicy
  n_envs: 2
  n_timesteps: 100000
  normalize:
    norm_obs: true
    norm_reward: false
  vec_env: dummy
  learning_rate: 0.001
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  train_freq: 2
  gradient_steps: 1
  gamma: 0.95
  tau: 0.01
  policy_kwargs:
    net_arch:
    - 64
    - 64
    use_sde: false
  eval_freq: 10000
  eval_roads: 8
eval_roads:
- - A
  - 2000500
- - B
  - 2000501
- - C
  - 2000502
- - D
  - 2000503
- - A
  - 2000504
- - B
  - 2000505
- - C
  - 2000506
- - D
  - 2000507
eval_freq: 10000
versions:
  rhes_gym: 0.1.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 644.4
best_eval_reward: -908.4881448717606
shipped_from:
  run: RHESSemiActive-v0_sac_s0
  model: best_model
