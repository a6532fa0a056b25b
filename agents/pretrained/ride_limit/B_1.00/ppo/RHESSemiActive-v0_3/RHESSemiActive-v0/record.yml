road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -969.8773663810327
mean_power_w: 4.986677555124691
rms_body_accel_mps2: 0.8741468438694469
host: x86_64 torch 2.13.0+cpu AVX2
