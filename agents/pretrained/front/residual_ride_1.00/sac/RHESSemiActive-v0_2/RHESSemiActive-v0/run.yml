env_id: RHESSemiActive-v0
algo: sac
seed: 1
conf_file: null
timesteps: 60000
n_envs: 8
env_kwargs:
  road_classes: &id001
  - A
  - B
  - C
  - D
  - mixed
  load_jump: resolve
  opening_exponent: 3.0
hyperparams:
  policy: MlpPolicy
  n_envs: 8
  n_timesteps: 60000
  normalize:
    norm_obs: true
    norm_reward: false
  learning_rate: 0.001
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 2
  gamma: 0.95
  tau: 0.01
  policy_kwargs:
    net_arch:
    - 64
    - 64
  env_kwargs:
    road_classes: *id001
  vec_env: batched
  eval_freq: 5000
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
  target_entropy: -6.0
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
eval_freq: 5000
versions:
  rhes_gym: 0.4.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 405.0
trained_timesteps: 60000
best_eval_reward: -903.4780826244803
best_eval_score: 6.437078419910579
shipped_from:
  run: runs/front/sac/residual_ride_1.00_s1
  model: best_model.zip
