road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -974.180006407282
mean_power_w: 7.032148444318646
rms_body_accel_mps2: 0.8939599216453594
host: x86_64 torch 2.13.0+cpu AVX2
