# PPO hyperparameters in rl-baselines3-zoo's format: an entry per env id over the `default` anchor (YAML merge
# keys), with only keys the zoo understands (SB3's PPO arguments and the zoo's n_envs, n_timesteps, policy,
# normalize). The zoo trains on them unchanged:
#   python -m rl_zoo3.train --algo ppo --env RHESSemiActive-v0 --gym-packages rhes_gym --conf-file agents/hyperparams/ppo.yml
# train.py reads them too, with its own settings from the `train_py` entry at the end (the zoo ignores it).
# One episode is 100 m after a 10 m warm-up: 1000 control steps at 10 m/s.
default: &default
  policy: MlpPolicy
  n_envs: 64               # the batched engine: 64 cars in one compiled call
  n_timesteps: 3000000
  normalize: {norm_obs: true, norm_reward: false}
  n_steps: 64              # 64 x 64 = 4096 steps per update
  batch_size: 1024
  n_epochs: 10
  gamma: 0.995             # a 2 s horizon at 100 Hz: the accumulator and the road's long waves matter
  gae_lambda: 0.95
  learning_rate: 1.0e-3
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: {net_arch: [64, 64], log_std_init: -1.0}

RHES-v0:
  <<: *default
  n_timesteps: 1000000     # one load per road class to find: the fixed front is the target

RHESSemiActive-v0:
  <<: *default
  # the learned action a correction to the skyhook-ADD rule's (agents/residual.py), and the first 200 k steps'
  # updates train the critic alone (train_py's critic_warmup below): learning starts at the strongest rule's
  # point, and fewer than half the steps suffice. From scratch (benchmarks/learning_curves/scratch_ppo.yml),
  # 3 M steps reached a best evaluation of -897.6 on the 8 evaluation roads (seeds 0-2), below the rule alone
  # (-787.7); this recipe -768.5 (docs/PERFORMANCE.md, docs/learning_curves_probes.json). The residual learns
  # faster at the larger learning rate: at 1e-3 it took 1.4 M steps to -779.6; 5e-4 and 3e-3 did worse
  n_timesteps: 1200000
  learning_rate: 2.0e-3
  env_wrapper:
    - agents.residual.ResidualRule: {rule: SkyhookADDRule, scale: 1.0}

# train.py only: vec_env (batched: rhes_gym.vector's one compiled call for all cars; dummy or subproc: SB3's
# vector envs over single envs), eval_freq (env steps between evaluations on fixed roads), eval_roads (how many),
# eval_classes (the classes they cycle over), critic_warmup (env steps whose updates train the value function
# alone, the policy frozen: agents.training.critic_warmup_callback; PPO only).
train_py:
  default: &train_py
    vec_env: batched
    eval_freq: 200000
    eval_roads: 8
    eval_roads_by_seed: false  # true: each training seed its own evaluation roads (seed 0: the shared ones)
    eval_classes: [A, B, C, D, mixed]   # the periodic evaluation cycles over these (default: the env's classes)
    critic_warmup: 0
  RHES-v0:
    <<: *train_py
    eval_freq: 100000
  RHESSemiActive-v0:
    <<: *train_py
    critic_warmup: 200000    # without it the residual left the rule in its first updates (1.5 M steps: -786.0 against -777.6)
