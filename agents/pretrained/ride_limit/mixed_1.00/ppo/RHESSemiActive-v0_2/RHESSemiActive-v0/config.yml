batch_size: 1024
clip_range: 0.2
ent_coef: 0.0
env_kwargs:
  opening_exponent: 3.0
env_wrapper:
- agents.residual.ResidualRule:
    rule: SkyhookADDRule
    scale: 1.0
    crossover_hz: 4.0
    hard_bypass: 0.0
    hard_load: 200.0
    soft_bypass: 1.0
    soft_load: 500.0
gae_lambda: 0.95
gamma: 0.995
learning_rate: 0.0003
n_envs: 64
n_epochs: 10
n_steps: 64
n_timesteps: 1000000
normalize:
  norm_obs: true
  norm_reward: false
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 64
  - 64
  log_std_init: -1.0
