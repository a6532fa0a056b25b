road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -879.5942989896479
mean_power_w: 3.980041323858107
rms_body_accel_mps2: 0.8273566074600979
host: x86_64 torch 2.13.0+cpu AVX512
