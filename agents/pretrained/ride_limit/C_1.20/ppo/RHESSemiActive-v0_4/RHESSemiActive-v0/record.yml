road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1219.8538608874355
mean_power_w: 13.239288228578527
rms_body_accel_mps2: 1.0344263699774587
host: x86_64 torch 2.13.0+cpu AVX512
