road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -996.5039649371184
mean_power_w: 8.742566923709031
rms_body_accel_mps2: 0.9174451980828912
host: x86_64 torch 2.13.0+cpu AVX512
