env_id: RHESSemiActive-v0
algo: ppo
seed: 0
conf_file: null
timesteps: 1200000
n_envs: 64
env_kwargs: {}
hyperparams:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 1200000
  normalize:
    norm_obs: true
    norm_reward: false
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.002
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  env_wrapper:
  - agents.residual.ResidualRule:
      rule: SkyhookADDRule
      scale: 1.0
  vec_env: batched
  eval_freq: 200000
  eval_roads: 8
  eval_roads_by_seed: false
  eval_classes:
  - A
  - B
  - C
  - D
  - mixed
  critic_warmup: 200000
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
eval_freq: 200000
versions:
  rhes_gym: 0.5.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 95.9
trained_timesteps: 1200128
best_eval_reward: -762.233525892801
best_eval_score: -762.233525892801
shipped_from:
  run: runs/learning_curves/ppo/new_s0
  model: best_model.zip
