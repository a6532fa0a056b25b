road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -887.1501853657061
mean_power_w: 4.114283525211315
rms_body_accel_mps2: 0.831843593508639
host: x86_64 torch 2.13.0+cpu AVX512
