road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -880.0590645457396
mean_power_w: 4.186373691965729
rms_body_accel_mps2: 0.8295025297133459
host: x86_64 torch 2.13.0+cpu AVX512
