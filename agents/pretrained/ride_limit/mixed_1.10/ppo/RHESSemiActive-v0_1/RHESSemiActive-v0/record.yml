road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -982.5756180198692
mean_power_w: 8.55696432281189
rms_body_accel_mps2: 0.9104666014476046
host: x86_64 torch 2.13.0+cpu AVX2
