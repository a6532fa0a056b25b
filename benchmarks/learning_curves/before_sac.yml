# The recipe before the batched engine (rhes-gym 0.1, the shipped models of that release), kept to re-run its
# learning curves: python benchmarks/learning_curves.py (see docs/PERFORMANCE.md).
# SAC hyperparameters in rl-baselines3-zoo's format (see ppo.yml); the zoo trains on them unchanged:
#   python -m rl_zoo3.train --algo sac --env RHESSemiActive-v0 --gym-packages rhes_gym --conf-file agents/hyperparams/sac.yml
default: &default
  policy: MlpPolicy
  n_envs: 2
  n_timesteps: 100000
  normalize: {norm_obs: true, norm_reward: false}
  learning_rate: 1.0e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  train_freq: 2
  gradient_steps: 1
  gamma: 0.95
  tau: 0.01
  policy_kwargs: {net_arch: [64, 64]}

RHES-v0:
  <<: *default
  n_timesteps: 60000

RHESSemiActive-v0:
  <<: *default

# train.py only (see ppo.yml)
train_py:
  default: &train_py
    vec_env: dummy
    eval_freq: 10000
    eval_roads: 8
