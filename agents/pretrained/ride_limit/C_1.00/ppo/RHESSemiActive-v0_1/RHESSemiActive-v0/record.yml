road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -928.604500332303
mean_power_w: 5.980476352686979
rms_body_accel_mps2: 0.8662996733948116
host: x86_64 torch 2.13.0+cpu AVX2
