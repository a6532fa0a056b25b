road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -927.3495629631059
mean_power_w: 5.4046403542059895
rms_body_accel_mps2: 0.8605708622652899
host: x86_64 torch 2.13.0+cpu AVX2
