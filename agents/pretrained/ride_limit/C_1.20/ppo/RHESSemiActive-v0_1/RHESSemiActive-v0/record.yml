road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1134.60948006322
mean_power_w: 13.413399974436027
rms_body_accel_mps2: 1.0062075973010023
host: x86_64 torch 2.13.0+cpu AVX2
