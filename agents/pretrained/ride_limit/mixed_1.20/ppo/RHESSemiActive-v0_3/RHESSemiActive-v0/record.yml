road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1165.4715144330764
mean_power_w: 8.725374080332104
rms_body_accel_mps2: 0.980293131562414
host: x86_64 torch 2.13.0+cpu AVX2
