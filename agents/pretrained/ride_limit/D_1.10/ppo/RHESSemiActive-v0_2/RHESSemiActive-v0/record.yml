road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -977.7124134203633
mean_power_w: 9.08643092163351
rms_body_accel_mps2: 0.9131204014362239
host: x86_64 torch 2.13.0+cpu AVX2
