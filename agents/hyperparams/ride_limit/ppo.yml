# The ride-limit recipe for PPO (python train.py --ride-limit L; agents/ride_limit.py says what each step does),
# in rl-baselines3-zoo's format. One recipe for every road class and limit: nothing here is tuned per class or
# per limit. train.py adds the base rule it picks at the limit as the env_wrapper (a residual on skyhook-ADD),
# written to the run's config.yml, so rl_zoo3.enjoy plays the unit; the zoo alone trains the residual without
# the ride constraint.
default: &default
  policy: MlpPolicy
  n_envs: 64               # the batched engine: 64 cars in one compiled call
  n_timesteps: 1000000     # 3-4 minutes (155-257 s a run, one thread each, two side by side on a 2-core AMD EPYC, 2026-12-25)
  normalize: {norm_obs: true, norm_reward: false}
  n_steps: 64              # 64 x 64 = 4096 steps per update
  batch_size: 1024
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  # 3e-4 after the critic's 200 k-step warm-up (train_py's critic_warmup below). Without a warm-up the front
  # study's residual left its base within 200 k steps at 1e-3 and 3e-4 and ended below it, and beat the rule at
  # 1e-4 (docs/front/per_class_shadd_lr*.json), the recipe until 2026-12-24. With it, on C at 1.1 (seed 0, best
  # periodic evaluation) 1e-4 gave 9.66 W, 3e-4 10.59 W and 1e-3 10.42 W against 9.99 W before; over every cell
  # and 5 seeds on the held-out roads the units of one class harvest more (C at 1.1 10.40 W against 9.83 W, C at
  # 1.2 14.00 against 13.19 W, B at 1.0 now within its limit), those of mixed roads at 1.0 and 1.1 a little less
  # (4.71 against 4.77 W, 9.00 against 9.38 W; their best checkpoints come soon after the warm-up; docs/RESULTS.md,
  # "Earlier rounds", lr1e-4_no_warmup, with the probes)
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  # the action noise (std 0.37): the deterministic policy that is scored loses power mid-run while the noisy one
  # trains (class C at 1.1, seed 0: 9.9 -> 3.8 W as the multiplier falls to 0; noise on the base's residual alone
  # raises its power by 13 %), and the best checkpoint comes before that. log std -2.5 keeps the power (9.0-9.8 W)
  # but harvests no more on the held-out roads (C 1.1: 9.56 W against 9.52; mixed 1.0: 4.80 against 4.82;
  # docs/front/recipe_noise.json), so the recipe keeps -1.0
  policy_kwargs: {net_arch: [64, 64], log_std_init: -1.0}
  # the bypass opening ((a + 1) / 2)^3: half of the action range covers openings 0-12.5 %, where the
  # power/ride trade-off bends (docs/FRONT.md)
  env_kwargs: {opening_exponent: 3.0}

RHESSemiActive-v0:
  <<: *default

RHES-v0:
  <<: *default

# train.py only (see ../ppo.yml): the periodic evaluation on 16 fixed roads of the training classes every
# 20 k steps (the checkpoints the best model is picked from) and the recipe's own settings: the PID gains of
# the multiplier (agents.multiplier.PIDLagrangian: on e = ride^2 / L^2 - 1 of each evaluation), its start, the
# base roads the rule is picked on, how far above the limit the picked rule may ride on them (base_slack, a
# fraction of L: the multiplier takes the ride down from there), the margin the multiplier and the best model
# keep below L in standard errors of the evaluated ride (margin_se; 0: the ride itself) and the residual's reach
# (agents.residual's scale)
# The PID gains: with kp 2, ki 1, kd 2 the multiplier was mostly its integral, and the evaluated ride crossed
# the limit in slow swings (0.1 either side on mixed roads at 1.2; docs/RESULTS.md, "Earlier rounds"). Probed on
# C at 1.1 and mixed roads at 1.2, seed 0, the RMS of the evaluated ride less L over each run's second half
# (its training roads, not the held-out ones): kp 2 ki 1 kd 2: 0.0225 and 0.0731; kp 10 ki 0.5 kd 5: 0.0123
# and 0.0956; kp 20 ki 0.25 kd 10: 0.0122 and 0.0347; kp 20 ki 1 kd 10 (kept): 0.0075 and 0.0239. Over all
# 27 units trained again with it, the median is 0.0141 against 0.0215 (docs/RESULTS.md, "How the ride held")
train_py:
  default: &train_py
    vec_env: batched
    eval_freq: 20000
    eval_roads: 16
    eval_roads_by_seed: false  # true: each training seed its own evaluation roads (seed 0: the shared ones)
    eval_classes: null       # the training classes (--road-classes): the limit holds on them
    critic_warmup: 200000    # env steps whose updates train the critic alone, the residual held at its base
    # balance_limits (several limits, agents.conditioned): each limit's rewards over its own running return
    # scale, so that the limit whose rewards vary most does not steer the shared update (without it, on C at
    # 1.0-1.3 the multiplier at 1.3 rose to 4-6 and every limit's policy softened: docs/RESULTS.md)
    ride_limit: {kp: 20.0, ki: 1.0, kd: 10.0, initial: 1.0, base_roads: 12, base_slack: 0.01, margin_se: 0.0,
                 scale: 1.0, balance_limits: true}
