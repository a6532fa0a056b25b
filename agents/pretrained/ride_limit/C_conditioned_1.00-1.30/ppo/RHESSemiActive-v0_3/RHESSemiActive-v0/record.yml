road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -932.0712252251465
mean_power_w: 5.119310128754327
rms_body_accel_mps2: 0.8599189011182115
host: x86_64 torch 2.13.0+cpu AVX512
