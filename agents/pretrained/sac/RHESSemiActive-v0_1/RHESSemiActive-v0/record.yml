road_class: C
speed: 10.0
seed: 1000000
episode_reward: -964.8311385229193
mean_power_w: 0.23100602366416007
rms_body_accel_mps2: 0.8283671130384088
replays:
  x86_64 torch 2.13.0+cpu AVX2: -964.8310577976479
