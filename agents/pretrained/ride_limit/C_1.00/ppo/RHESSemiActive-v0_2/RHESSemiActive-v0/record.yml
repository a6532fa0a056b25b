road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -916.3921257318351
mean_power_w: 6.438730137851743
rms_body_accel_mps2: 0.8654488241952242
host: x86_64 torch 2.13.0+cpu AVX512
