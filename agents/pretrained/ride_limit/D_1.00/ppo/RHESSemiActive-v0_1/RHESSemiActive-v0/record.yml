road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -877.3753361010448
mean_power_w: 2.25866758155628
rms_body_accel_mps2: 0.8099566447763284
host: x86_64 torch 2.13.0+cpu AVX2
