road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1216.0581071222794
mean_power_w: 13.53899104920513
rms_body_accel_mps2: 1.035393361809447
host: x86_64 torch 2.13.0+cpu AVX2
