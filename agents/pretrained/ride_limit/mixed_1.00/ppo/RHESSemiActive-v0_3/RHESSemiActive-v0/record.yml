road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -880.9643302332678
mean_power_w: 3.859748806569264
rms_body_accel_mps2: 0.8268053142535119
host: x86_64 torch 2.13.0+cpu AVX512
