road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -981.7106673453249
mean_power_w: 9.379664562434419
rms_body_accel_mps2: 0.9171712755829764
host: x86_64 torch 2.13.0+cpu AVX2
