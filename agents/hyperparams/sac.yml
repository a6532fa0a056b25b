# SAC hyperparameters in rl-baselines3-zoo's format (see ppo.yml); the zoo trains on them unchanged:
#   python -m rl_zoo3.train --algo sac --env RHESSemiActive-v0 --gym-packages rhes_gym --conf-file agents/hyperparams/sac.yml
default: &default
  policy: MlpPolicy
  n_envs: 8                # the batched engine: 8 cars in one compiled call
  n_timesteps: 100000
  normalize: {norm_obs: true, norm_reward: false}
  learning_rate: 1.0e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 2        # 2 updates per 8 transitions: as many updates per step of data as before
  gamma: 0.95
  tau: 0.01
  policy_kwargs: {net_arch: [64, 64]}
  env_kwargs: {road_classes: [A, B, C, D, mixed]}   # mixed roads in training too: they are in the evaluation

RHES-v0:
  <<: *default
  n_timesteps: 60000

RHESSemiActive-v0:
  <<: *default
  # the learned action a correction to the skyhook rule's on the bypass (agents/residual.py): learning starts
  # at the rule's point. From scratch, SAC beat the best fixed setting on classes B and C but not clear of the
  # half-widths on mixed roads (+125.0 against 151.5); 300 k steps did not help (best evaluation at 20 k)
  env_wrapper:
    - agents.residual.ResidualRule: {rule: SkyhookRule, scale: 1.0}
  target_entropy: -6.0     # less exploration noise around the rule than SAC's default (-2 for two actions)

# train.py only (see ppo.yml)
train_py:
  default: &train_py
    vec_env: batched
    eval_freq: 10000
    eval_roads: 8
    eval_roads_by_seed: false  # true: each training seed its own evaluation roads (seed 0: the shared ones)
    eval_classes: [A, B, C, D, mixed]   # the periodic evaluation cycles over these (default: the env's classes)
    critic_warmup: 0                    # PPO's alone: SAC's learning_starts is its burn-in
