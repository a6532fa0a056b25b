road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -944.7376552333393
mean_power_w: 5.571814853792592
rms_body_accel_mps2: 0.8691938309115349
host: x86_64 torch 2.13.0+cpu AVX512
