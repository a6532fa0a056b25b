road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -910.8693594187133
mean_power_w: 6.497498152222472
rms_body_accel_mps2: 0.8637207664729938
host: x86_64 torch 2.13.0+cpu AVX512
