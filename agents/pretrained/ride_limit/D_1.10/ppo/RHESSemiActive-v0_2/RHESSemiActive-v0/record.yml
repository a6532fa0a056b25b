road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -978.812523731846
mean_power_w: 9.108567274966417
rms_body_accel_mps2: 0.9137359173406621
host: x86_64 torch 2.13.0+cpu AVX2
