road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -956.7868626067833
mean_power_w: 6.015051786484389
rms_body_accel_mps2: 0.8780397040971737
host: x86_64 torch 2.13.0+cpu AVX2
