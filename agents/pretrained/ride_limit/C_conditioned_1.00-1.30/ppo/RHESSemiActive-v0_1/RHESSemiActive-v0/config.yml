batch_size: 1024
clip_range: 0.2
ent_coef: 0.0
env_kwargs:
  opening_exponent: 3.0
env_wrapper:
- agents.conditioned.LimitConditioned:
    limits:
    - 1.0
    - 1.1
    - 1.2
    - 1.3
    bases:
    - rule: SkyhookADDRule
      crossover_hz: 2.5
      hard_bypass: 0.0
      hard_load: 200.0
      soft_bypass: 0.5
      soft_load: 500.0
    - rule: SkyhookRule
      hard_bypass: 0.0
      hard_load: 200.0
      soft_bypass: 0.5
      soft_load: 500.0
    - rule: FixedSetting
      bypass: 0.02
      load: 500.0
    - rule: FixedSetting
      bypass: 0.0
      load: 200.0
    scale: 1.0
gae_lambda: 0.95
gamma: 0.995
learning_rate: 0.0003
n_envs: 64
n_epochs: 10
n_steps: 64
n_timesteps: 4000000
normalize:
  norm_obs: true
  norm_reward: false
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 64
  - 64
  log_std_init: -1.0
