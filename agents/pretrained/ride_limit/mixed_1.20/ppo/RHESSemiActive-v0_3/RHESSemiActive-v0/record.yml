road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1063.5511323803928
mean_power_w: 5.958797510992577
rms_body_accel_mps2: 0.919568084173669
host: x86_64 torch 2.13.0+cpu AVX2
