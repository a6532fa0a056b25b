road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -854.7803388160122
mean_power_w: 3.2335534651368465
rms_body_accel_mps2: 0.8095000104461426
host: x86_64 torch 2.13.0+cpu AVX2
