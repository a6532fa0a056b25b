road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -985.1702760421938
mean_power_w: 10.55234329989169
rms_body_accel_mps2: 0.9284338359118305
host: x86_64 torch 2.13.0+cpu AVX512
