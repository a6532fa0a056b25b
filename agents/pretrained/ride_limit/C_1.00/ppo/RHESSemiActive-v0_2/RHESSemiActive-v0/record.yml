road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -898.5809013938365
mean_power_w: 5.804802389332441
rms_body_accel_mps2: 0.8523422924165385
host: x86_64 torch 2.13.0+cpu AVX2
