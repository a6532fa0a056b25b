road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1157.568193854509
mean_power_w: 14.330252594288893
rms_body_accel_mps2: 1.021290419319728
host: x86_64 torch 2.13.0+cpu AVX512
