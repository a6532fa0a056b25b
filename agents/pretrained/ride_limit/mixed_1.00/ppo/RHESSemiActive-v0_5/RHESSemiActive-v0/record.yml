road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -875.7282158424338
mean_power_w: 4.167090629998319
rms_body_accel_mps2: 0.827471443502605
host: x86_64 torch 2.13.0+cpu AVX2
