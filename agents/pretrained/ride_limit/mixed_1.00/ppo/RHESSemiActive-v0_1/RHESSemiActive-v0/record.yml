road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -882.6319098107658
mean_power_w: 4.366957931592555
rms_body_accel_mps2: 0.8322972203320624
host: x86_64 torch 2.13.0+cpu AVX2
