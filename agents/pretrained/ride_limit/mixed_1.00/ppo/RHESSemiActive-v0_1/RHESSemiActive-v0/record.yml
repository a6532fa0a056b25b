road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -871.4928643638644
mean_power_w: 4.11106330545941
rms_body_accel_mps2: 0.8251281569784993
host: x86_64 torch 2.13.0+cpu AVX512
