road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1156.1117235079175
mean_power_w: 13.679798940493862
rms_body_accel_mps2: 1.0157911869622456
host: x86_64 torch 2.13.0+cpu AVX512
