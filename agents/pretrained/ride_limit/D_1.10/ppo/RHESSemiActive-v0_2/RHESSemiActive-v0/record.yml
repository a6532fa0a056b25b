road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -959.4625179512167
mean_power_w: 6.281044169455192
rms_body_accel_mps2: 0.8814796143293432
host: x86_64 torch 2.13.0+cpu AVX512
