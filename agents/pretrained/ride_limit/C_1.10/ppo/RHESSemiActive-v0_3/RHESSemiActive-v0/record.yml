road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -999.8229109143393
mean_power_w: 10.545993695005114
rms_body_accel_mps2: 0.9339465965120026
host: x86_64 torch 2.13.0+cpu AVX512
