env_id: RHESSemiActive-v0
algo: ppo
seed: 5
conf_file: null
timesteps: 1000000
n_envs: 64
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
  road_classes: C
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
  - C
  critic_warmup: 0
  env_wrapper:
  - agents.residual.ResidualRule:
      rule: SkyhookADDRule
      scale: 1.0
      crossover_hz: 2.5
      hard_load: 200.0
      soft_load: 500.0
      hard_bypass: 0.0
      soft_bypass: 0.5
eval_roads:
- - C
  - 2000500
- - C
  - 2000501
- - C
  - 2000502
- - C
  - 2000503
- - C
  - 2000504
- - C
  - 2000505
- - C
  - 2000506
- - C
  - 2000507
eval_freq: 20000
versions:
  rhes_gym: 0.5.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 172.4
trained_timesteps: 1003520
best_eval_reward: -847.0026399177309
best_eval_score: 5.575949815884812
shipped_from:
  run: runs/front_per_class/ppo/residual_ride_1.00_on_C_lam1_evaldual_passiveride_shadd_lr0.0001_s5
  model: best_model.zip
