road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -871.1746930848147
mean_power_w: 4.109931117185062
rms_body_accel_mps2: 0.8249810158134906
host: x86_64 torch 2.13.0+cpu AVX2
