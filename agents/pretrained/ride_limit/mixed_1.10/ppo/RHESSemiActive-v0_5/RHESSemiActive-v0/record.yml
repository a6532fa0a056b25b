road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -980.9707223937547
mean_power_w: 8.50293977118415
rms_body_accel_mps2: 0.9093784583443704
host: x86_64 torch 2.13.0+cpu AVX2
