road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1168.6221134145094
mean_power_w: 11.059934763459058
rms_body_accel_mps2: 0.9998560451247179
host: x86_64 torch 2.13.0+cpu AVX512
