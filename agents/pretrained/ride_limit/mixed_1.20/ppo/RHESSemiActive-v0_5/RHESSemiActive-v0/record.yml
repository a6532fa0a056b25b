road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1200.374148376514
mean_power_w: 14.296723742911778
rms_body_accel_mps2: 1.0357573514567695
host: x86_64 torch 2.13.0+cpu AVX512
