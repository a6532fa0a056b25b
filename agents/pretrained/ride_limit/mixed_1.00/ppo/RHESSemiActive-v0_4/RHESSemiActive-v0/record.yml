road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -874.9979099259834
mean_power_w: 4.093116210403708
rms_body_accel_mps2: 0.8264596137930031
host: x86_64 torch 2.13.0+cpu AVX2
