road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -990.6439683606233
mean_power_w: 8.24777005928631
rms_body_accel_mps2: 0.9109457695843631
host: x86_64 torch 2.13.0+cpu AVX2
