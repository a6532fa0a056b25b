road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1139.2390495096738
mean_power_w: 12.36268121348938
rms_body_accel_mps2: 0.9996486921002244
host: x86_64 torch 2.13.0+cpu AVX2
