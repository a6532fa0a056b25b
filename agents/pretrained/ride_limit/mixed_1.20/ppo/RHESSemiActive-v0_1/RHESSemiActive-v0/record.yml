road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1198.039598664137
mean_power_w: 10.459141590084128
rms_body_accel_mps2: 1.0055488168758675
host: x86_64 torch 2.13.0+cpu AVX2
