road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -860.6011578977609
mean_power_w: 3.408520563177644
rms_body_accel_mps2: 0.81372258934183
host: x86_64 torch 2.13.0+cpu AVX2
