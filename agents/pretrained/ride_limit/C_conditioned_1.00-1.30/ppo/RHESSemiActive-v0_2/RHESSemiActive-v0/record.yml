road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -944.8188388829312
mean_power_w: 3.640522282831335
rms_body_accel_mps2: 0.8516767075253773
host: x86_64 torch 2.13.0+cpu AVX512
