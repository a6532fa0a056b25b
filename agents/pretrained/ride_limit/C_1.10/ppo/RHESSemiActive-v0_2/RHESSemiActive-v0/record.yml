road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -999.5577827145829
mean_power_w: 9.864232559072924
rms_body_accel_mps2: 0.9281201922358121
host: x86_64 torch 2.13.0+cpu AVX512
