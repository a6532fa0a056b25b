road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -873.2596071167949
mean_power_w: 3.3600509075980654
rms_body_accel_mps2: 0.8187440485526134
host: x86_64 torch 2.13.0+cpu AVX2
