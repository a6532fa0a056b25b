road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -879.9446913113361
mean_power_w: 4.261518007328446
rms_body_accel_mps2: 0.8301618286635758
host: x86_64 torch 2.13.0+cpu AVX2
