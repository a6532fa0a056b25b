road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -876.791721557299
mean_power_w: 4.1691929659621145
rms_body_accel_mps2: 0.8279458041646
host: x86_64 torch 2.13.0+cpu AVX512
