road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -886.859770428352
mean_power_w: 2.3132539950609363
rms_body_accel_mps2: 0.8146123397405629
host: x86_64 torch 2.13.0+cpu AVX2
