road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -934.0324841073533
mean_power_w: 7.601530873481626
rms_body_accel_mps2: 0.8829868320658975
host: x86_64 torch 2.13.0+cpu AVX2
