road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -881.7863806153033
mean_power_w: 4.29429641174016
rms_body_accel_mps2: 0.8312545831698894
host: x86_64 torch 2.13.0+cpu AVX2
