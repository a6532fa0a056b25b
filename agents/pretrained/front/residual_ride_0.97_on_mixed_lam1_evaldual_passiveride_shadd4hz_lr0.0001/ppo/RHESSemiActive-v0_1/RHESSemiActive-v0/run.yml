env_id: RHESSemiActive-v0
algo: ppo
seed: 0
conf_file: null
timesteps: 1000000
n_envs: 64
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
  road_classes: mixed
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
  learning_rate: 0.0001
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  vec_env: batched
  eval_freq: 20000
  eval_roads: 8
  eval_classes:
  - mixed
  critic_warmup: 0
  env_wrapper:
  - agents.residual.ResidualRule:
      rule: SkyhookADDRule
      scale: 1.0
      crossover_hz: 4.0
      hard_load: 200.0
      soft_load: 500.0
      hard_bypass: 0.0
      soft_bypass: 1.0
eval_roads:
- - mixed
  - 2000500
- - mixed
  - 2000501
- - mixed
  - 2000502
- - mixed
  - 2000503
- - mixed
  - 2000504
- - mixed
  - 2000505
- - mixed
  - 2000506
- - mixed
  - 2000507
eval_freq: 20000
versions:
  rhes_gym: 0.5.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 203.3
trained_timesteps: 1003520
best_eval_reward: -952.5343274306513
best_eval_score: 5.152575792923845
shipped_from:
  run: runs/front_per_class/ppo/residual_ride_0.97_on_mixed_lam1_evaldual_passiveride_shadd4hz_lr0.0001_s0
  model: best_model.zip
