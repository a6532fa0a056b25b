road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1106.5828355517428
mean_power_w: 12.480750099310985
rms_body_accel_mps2: 0.9889595219876708
host: x86_64 torch 2.13.0+cpu AVX2
