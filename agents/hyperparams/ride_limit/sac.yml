# The ride-limit recipe for SAC (python train.py --algo sac --ride-limit L; agents/ride_limit.py), in
# rl-baselines3-zoo's format: see ppo.yml beside this file. SAC's replay buffer re-weights each stored reward
# with the multiplier of the moment it is sampled (agents.lagrangian.RelabelledReplayBuffer).
default: &default
  policy: MlpPolicy
  n_envs: 8
  n_timesteps: 60000
  normalize: {norm_obs: true, norm_reward: false}
  learning_rate: 1.0e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 2
  gamma: 0.95
  tau: 0.01
  target_entropy: -6.0     # less exploration noise around the rule than SAC's default (-2 for two actions)
  policy_kwargs: {net_arch: [64, 64]}
  env_kwargs: {opening_exponent: 3.0}

RHESSemiActive-v0:
  <<: *default

RHES-v0:
  <<: *default

# The PID gains stay kp 2, ki 1, kd 2 here (PPO's are 20, 1, 10): SAC's replay buffer re-weights every stored
# reward with the multiplier at once, so it answers the multiplier within an evaluation or two, and PPO's gains
# make it swing. Probed on C at 1.1 and mixed roads at 1.2, seed 0, the RMS of the evaluated ride less L over
# each run's second half (6 evaluations, its training roads): kp 2 ki 1 kd 2: 0.0295 and 0.1196; kp 20 ki 1
# kd 10: 0.0967 and 0.1932 (the multiplier between 0 and 8.4, and 0 and 24)
train_py:
  default: &train_py
    vec_env: batched
    eval_freq: 5000
    eval_roads: 16
    eval_roads_by_seed: false  # true: each training seed its own evaluation roads (seed 0: the shared ones)
    eval_classes: null       # the training classes (--road-classes): the limit holds on them
    critic_warmup: 0
    ride_limit: {kp: 2.0, ki: 1.0, kd: 2.0, initial: 1.0, base_roads: 12, base_slack: 0.01, margin_se: 0.0, scale: 1.0}
