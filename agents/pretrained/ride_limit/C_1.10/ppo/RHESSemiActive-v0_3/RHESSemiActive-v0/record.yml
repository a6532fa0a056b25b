road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1000.8949894609766
mean_power_w: 9.40331832986891
rms_body_accel_mps2: 0.9247406100705465
host: x86_64 torch 2.13.0+cpu AVX2
