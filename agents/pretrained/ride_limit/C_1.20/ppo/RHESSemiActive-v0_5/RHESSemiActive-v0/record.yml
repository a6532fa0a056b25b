road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1133.1172993970738
mean_power_w: 12.088874248800952
rms_body_accel_mps2: 0.9953314713105329
host: x86_64 torch 2.13.0+cpu AVX2
