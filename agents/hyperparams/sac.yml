# SAC hyperparameters, keyed by env id; each entry is laid over `default` (rl-baselines3-zoo convention).
# Keys beyond SB3's SAC arguments: see ppo.yml.
default:
  policy: MlpPolicy
  n_envs: 2
  n_timesteps: 100000
  normalize: {norm_obs: true, norm_reward: false}
  vec_env: dummy
  learning_rate: 1.0e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  train_freq: 2
  gradient_steps: 1
  gamma: 0.95
  tau: 0.01
  policy_kwargs: {net_arch: [64, 64]}
  eval_freq: 10000
  eval_roads: 8

RHES-v0:
  n_timesteps: 60000

RHESSemiActive-v0: {}
