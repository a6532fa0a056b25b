road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -932.4059275381546
mean_power_w: 4.9562195307791095
rms_body_accel_mps2: 0.8585725624946725
host: x86_64 torch 2.13.0+cpu AVX512
