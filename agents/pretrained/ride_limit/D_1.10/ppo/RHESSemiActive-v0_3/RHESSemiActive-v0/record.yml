road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -979.6573378733494
mean_power_w: 8.638187281791442
rms_body_accel_mps2: 0.9100302493453001
host: x86_64 torch 2.13.0+cpu AVX2
