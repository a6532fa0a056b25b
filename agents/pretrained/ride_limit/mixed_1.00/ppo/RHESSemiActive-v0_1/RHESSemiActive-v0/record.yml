road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -877.7277380949982
mean_power_w: 4.324244983420785
rms_body_accel_mps2: 0.8298079291027115
host: x86_64 torch 2.13.0+cpu AVX2
