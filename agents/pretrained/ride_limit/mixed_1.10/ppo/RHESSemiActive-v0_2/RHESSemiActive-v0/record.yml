road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1007.0207446381203
mean_power_w: 8.344355453315087
rms_body_accel_mps2: 0.918105953799828
host: x86_64 torch 2.13.0+cpu AVX2
