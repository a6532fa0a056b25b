env_id: RHESSemiActive-v0
algo: ppo
seed: 2
conf_file: null
timesteps: 1000000
n_envs: 64
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
hyperparams:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 1000000
  normalize:
    norm_obs: true
    norm_reward: false
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.001
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  vec_env: batched
  eval_freq: 100000
  eval_roads: 8
  eval_classes:
  - A
  - B
  - C
  - D
  - mixed
  env_wrapper:
  - agents.residual.ResidualRule:
      rule: SkyhookRule
      scale: 1.0
eval_roads:
- - A
  - 2000500
- - B
  - 2000501
- - C
  - 2000502
- - D
  - 2000503
- - mixed
  - 2000504
- - A
  - 2000505
- - B
  - 2000506
- - C
  - 2000507
eval_freq: 100000
versions:
  rhes_gym: 0.4.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 416.0
trained_timesteps: 1003520
best_eval_reward: -791.9422587031315
best_eval_score: 3.4298247253107608
shipped_from:
  run: runs/front/ppo/residual_ride_1.00_s2
  model: best_model.zip
