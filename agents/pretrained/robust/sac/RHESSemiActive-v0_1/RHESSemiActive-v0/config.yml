batch_size: 256
buffer_size: 200000
env_kwargs:
  road_classes:
  - A
  - B
  - C
  - D
  - mixed
env_wrapper:
- agents.residual.ResidualRule:
    rule: SkyhookRule
    scale: 1.0
gamma: 0.95
gradient_steps: 2
learning_rate: 0.001
learning_starts: 5000
n_envs: 8
n_timesteps: 100000
normalize:
  norm_obs: true
  norm_reward: false
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 64
  - 64
target_entropy: -6.0
tau: 0.01
train_freq: 1
