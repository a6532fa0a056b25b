road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1020.4508710210672
mean_power_w: 8.378196682305132
rms_body_accel_mps2: 0.9235524025629458
host: x86_64 torch 2.13.0+cpu AVX512
