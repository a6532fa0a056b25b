road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -989.6286177281892
mean_power_w: 8.371020463540502
rms_body_accel_mps2: 0.9116091827434942
host: x86_64 torch 2.13.0+cpu AVX512
