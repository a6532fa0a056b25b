road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1215.8795434212154
mean_power_w: 15.504974603957375
rms_body_accel_mps2: 1.0500751072184282
host: x86_64 torch 2.13.0+cpu AVX512
