env_id: RHES-v0
algo: ppo
seed: 0
timesteps: 300000
n_envs: 4
env_kwargs: {}
hyperparams:
  policy: MlpPolicy
  n_envs: 4
  n_timesteps: 300000
  normalize:
    norm_obs: true
    norm_reward: false
  vec_env: dummy
  n_steps: 1024
  batch_size: 256
  n_epochs: 10
  gamma: 0.95
  gae_lambda: 0.9
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  eval_freq: 30000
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
eval_freq: 30000
versions:
  rhes_gym: 0.1.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 380.5
best_eval_reward: 576.0212143731667
shipped_from:
  run: RHES-v0_ppo_s0
  model: best_model
