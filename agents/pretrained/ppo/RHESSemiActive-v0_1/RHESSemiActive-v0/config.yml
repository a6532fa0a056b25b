batch_size: 256
clip_range: 0.2
ent_coef: 0.0
gae_lambda: 0.9
gamma: 0.95
learning_rate: 0.0003
n_envs: 4
n_epochs: 10
n_steps: 1024
n_timesteps: 1200000
normalize:
  norm_obs: true
  norm_reward: false
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 64
  - 64
  log_std_init: -1.0
