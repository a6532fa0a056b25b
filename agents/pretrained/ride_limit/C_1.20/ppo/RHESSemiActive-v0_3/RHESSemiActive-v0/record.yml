road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1140.9391160135774
mean_power_w: 14.506735601637006
rms_body_accel_mps2: 1.0168724630211428
host: x86_64 torch 2.13.0+cpu AVX512
