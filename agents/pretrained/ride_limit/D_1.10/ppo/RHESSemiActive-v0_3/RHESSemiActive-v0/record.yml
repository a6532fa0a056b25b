road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -971.2935234629076
mean_power_w: 8.00292647165162
rms_body_accel_mps2: 0.9012788633939264
host: x86_64 torch 2.13.0+cpu AVX512
