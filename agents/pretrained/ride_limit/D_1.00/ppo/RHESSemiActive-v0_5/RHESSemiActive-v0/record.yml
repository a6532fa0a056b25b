road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -855.3592037724108
mean_power_w: 3.2462365835037876
rms_body_accel_mps2: 0.8098753812789911
host: x86_64 torch 2.13.0+cpu AVX2
