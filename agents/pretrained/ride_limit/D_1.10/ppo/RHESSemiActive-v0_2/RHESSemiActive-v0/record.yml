road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -978.2445372505065
mean_power_w: 9.044674901702226
rms_body_accel_mps2: 0.9129689647857587
host: x86_64 torch 2.13.0+cpu AVX2
