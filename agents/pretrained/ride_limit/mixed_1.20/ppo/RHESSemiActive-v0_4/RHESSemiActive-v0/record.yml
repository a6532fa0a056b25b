road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1170.3427639627196
mean_power_w: 11.10200638212988
rms_body_accel_mps2: 1.000793350917622
host: x86_64 torch 2.13.0+cpu AVX2
