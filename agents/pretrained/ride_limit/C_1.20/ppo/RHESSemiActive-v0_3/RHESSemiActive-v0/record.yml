road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1208.2256379530143
mean_power_w: 13.839629079829368
rms_body_accel_mps2: 1.0349877885622008
host: x86_64 torch 2.13.0+cpu AVX2
