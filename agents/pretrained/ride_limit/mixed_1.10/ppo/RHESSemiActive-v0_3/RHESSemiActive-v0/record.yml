road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -962.2320719478279
mean_power_w: 8.806521841460496
rms_body_accel_mps2: 0.9046877035733079
host: x86_64 torch 2.13.0+cpu AVX2
