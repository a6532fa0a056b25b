road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1182.3636348332236
mean_power_w: 12.740293595112943
rms_body_accel_mps2: 1.0176991929393888
host: x86_64 torch 2.13.0+cpu AVX2
