road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -925.4932649745896
mean_power_w: 5.054146518618547
rms_body_accel_mps2: 0.8566141627972609
host: x86_64 torch 2.13.0+cpu AVX2
