road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -988.2810239117932
mean_power_w: 10.20395818711201
rms_body_accel_mps2: 0.9266833149383151
host: x86_64 torch 2.13.0+cpu AVX2
