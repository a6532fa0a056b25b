road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -965.9134541254886
mean_power_w: 6.362495425856383
rms_body_accel_mps2: 0.8847846346615862
host: x86_64 torch 2.13.0+cpu AVX2
