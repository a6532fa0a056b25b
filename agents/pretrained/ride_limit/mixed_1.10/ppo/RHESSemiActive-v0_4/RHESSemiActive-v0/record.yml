road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1006.0199707931213
mean_power_w: 8.262292418541831
rms_body_accel_mps2: 0.9170208331058232
host: x86_64 torch 2.13.0+cpu AVX512
