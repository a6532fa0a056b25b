road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1226.6043068869544
mean_power_w: 10.6662910880092
rms_body_accel_mps2: 1.0171412294941158
host: x86_64 torch 2.13.0+cpu AVX2
