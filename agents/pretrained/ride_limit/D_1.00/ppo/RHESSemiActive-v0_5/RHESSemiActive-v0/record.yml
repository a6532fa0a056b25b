road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -854.5605125956838
mean_power_w: 3.2407744222824038
rms_body_accel_mps2: 0.8094737007084994
host: x86_64 torch 2.13.0+cpu AVX512
