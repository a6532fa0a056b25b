road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1135.1393332842208
mean_power_w: 13.410632988826732
rms_body_accel_mps2: 1.0063723505355864
host: x86_64 torch 2.13.0+cpu AVX2
