# PPO hyperparameters, keyed by env id; each entry is laid over `default` (rl-baselines3-zoo convention).
# Keys beyond SB3's PPO arguments: n_envs, n_timesteps, policy, normalize (VecNormalize kwargs or a bool),
# eval_freq (steps between evaluations on fixed roads), eval_roads (how many), vec_env (dummy | subproc).
# One episode is 100 m after a 10 m warm-up: 1000 control steps at 10 m/s.
default:
  policy: MlpPolicy
  n_envs: 4
  n_timesteps: 1200000   # python train.py: 7.5 min on this 2-core machine
  normalize: {norm_obs: true, norm_reward: false}
  vec_env: dummy
  n_steps: 1024
  batch_size: 256
  n_epochs: 10
  gamma: 0.95          # the reward is almost immediate: a 20-step (0.2 s) horizon covers the body mode
  gae_lambda: 0.9
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [64, 64], log_std_init: -1.0}
  eval_freq: 100000
  eval_roads: 8

RHES-v0:
  n_timesteps: 300000    # one load per road class to find: the fixed front is the target
  eval_freq: 30000

RHESSemiActive-v0: {}
