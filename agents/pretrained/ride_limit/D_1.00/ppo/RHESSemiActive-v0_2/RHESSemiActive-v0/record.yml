road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -862.2522587128535
mean_power_w: 2.1773685498563347
rms_body_accel_mps2: 0.8025331231933956
host: x86_64 torch 2.13.0+cpu AVX2
