road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -937.9179528729484
mean_power_w: 5.8612350511435265
rms_body_accel_mps2: 0.8690220300627265
host: x86_64 torch 2.13.0+cpu AVX2
