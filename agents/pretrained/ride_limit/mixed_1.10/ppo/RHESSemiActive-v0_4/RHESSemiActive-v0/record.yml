road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -985.8256920958886
mean_power_w: 8.719249812385899
rms_body_accel_mps2: 0.9131191595360015
host: x86_64 torch 2.13.0+cpu AVX2
