road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1221.2347245395424
mean_power_w: 13.573628398269515
rms_body_accel_mps2: 1.0374214829363957
host: x86_64 torch 2.13.0+cpu AVX2
