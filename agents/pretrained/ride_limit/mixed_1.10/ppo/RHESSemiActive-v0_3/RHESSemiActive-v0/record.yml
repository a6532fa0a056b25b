road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -973.2729211808577
mean_power_w: 8.849468098474574
rms_body_accel_mps2: 0.9093637378964778
host: x86_64 torch 2.13.0+cpu AVX2
