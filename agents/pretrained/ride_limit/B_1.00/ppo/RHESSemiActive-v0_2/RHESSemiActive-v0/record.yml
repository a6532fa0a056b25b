road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -967.8865810229934
mean_power_w: 5.601740822986688
rms_body_accel_mps2: 0.878830386560251
host: x86_64 torch 2.13.0+cpu AVX2
