# SAC's batched recipe before its policy became a residual on the skyhook rule (agents/hyperparams/sac.yml):
# the "scratch" set-up of benchmarks/learning_curves.py, kept so that its curves can be made again.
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

# train.py only (see ppo.yml)
train_py:
  default: &train_py
    vec_env: batched
    eval_freq: 10000
    eval_roads: 8
    eval_classes: [A, B, C, D, mixed]   # the periodic evaluation cycles over these (default: the env's classes)
