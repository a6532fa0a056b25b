road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -882.5262123445904
mean_power_w: 4.154565579256155
rms_body_accel_mps2: 0.8302544372446955
host: x86_64 torch 2.13.0+cpu AVX512
