road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -974.2874819064783
mean_power_w: 7.862624483268715
rms_body_accel_mps2: 0.9012367119257964
host: x86_64 torch 2.13.0+cpu AVX2
