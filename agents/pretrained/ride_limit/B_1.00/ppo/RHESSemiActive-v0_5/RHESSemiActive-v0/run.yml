env_id: RHESSemiActive-v0
algo: ppo
seed: 4
conf_file: agents/hyperparams/ride_limit/ppo.yml
timesteps: 1000000
n_envs: 64
env_kwargs:
  opening_exponent: 3.0
  road_classes: B
hyperparams:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 1000000
  normalize:
    norm_obs: true
    norm_reward: false
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  env_kwargs:
    opening_exponent: 3.0
  vec_env: batched
  eval_freq: 20000
  eval_roads: 16
  eval_roads_by_seed: false
  eval_classes: null
  critic_warmup: 200000
  ride_limit:
    kp: 20.0
    ki: 1.0
    kd: 10.0
    initial: 1.0
    base_roads: 12
    base_slack: 0.01
    margin_se: 0.0
    scale: 1.0
  env_wrapper:
  - agents.residual.ResidualRule:
      rule: SkyhookADDRule
      scale: 1.0
      crossover_hz: 2.5
      hard_bypass: 0.0
      hard_load: 200.0
      soft_bypass: 0.5
      soft_load: 500.0
eval_roads:
- - B
  - 2000500
- - B
  - 2000501
- - B
  - 2000502
- - B
  - 2000503
- - B
  - 2000504
- - B
  - 2000505
- - B
  - 2000506
- - B
  - 2000507
- - B
  - 2000508
- - B
  - 2000509
- - B
  - 2000510
- - B
  - 2000511
- - B
  - 2000512
- - B
  - 2000513
- - B
  - 2000514
- - B
  - 2000515
eval_freq: 20000
ride_limit:
  limit: 1.0
  settings:
    initial: 1.0
    base_roads: 12
    scale: 1.0
    base_slack: 0.01
    margin_se: 0.0
    kp: 20.0
    ki: 1.0
    kd: 10.0
  base: skyhook-ADD 2.5 Hz bypass 0/0.5 load 200
  base_candidates:
  - rule: skyhook-ADD 1.5 Hz bypass 0/0.5 load 200
    power_w: 1.1035821465957358
    ride: 0.9678827989098365
  - rule: skyhook-ADD 1.5 Hz bypass 0/1 load 200
    power_w: 0.6879518035321567
    ride: 0.9100094092886747
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/0.5 load 200
    power_w: 0.8677417938926268
    ride: 0.9465943290754234
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/1 load 200
    power_w: 0.5223124033704362
    ride: 0.8901341405650868
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/0.5 load 200
    power_w: 0.6309851066081572
    ride: 0.9590845861590361
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/1 load 200
    power_w: 0.36052031144139257
    ride: 0.8973403168157686
  - rule: skyhook-ADD 2.5 Hz bypass 0/0.5 load 200
    power_w: 1.2530903711611092
    ride: 0.9808614157877542
  - rule: skyhook-ADD 2.5 Hz bypass 0/1 load 200
    power_w: 0.8290767454320515
    ride: 0.918644686884599
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/0.5 load 200
    power_w: 0.9861984662413416
    ride: 0.9549554491727773
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/1 load 200
    power_w: 0.6316755712663304
    ride: 0.8927056420912862
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/0.5 load 200
    power_w: 0.6807877885584351
    ride: 0.9566447219738157
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/1 load 200
    power_w: 0.4258093790749166
    ride: 0.8920042059718195
  - rule: skyhook-ADD 4 Hz bypass 0/0.5 load 200
    power_w: 1.4899067810490656
    ride: 1.0154178585161764
  - rule: skyhook-ADD 4 Hz bypass 0/1 load 200
    power_w: 1.04892964437178
    ride: 0.9490276223534622
  - rule: skyhook-ADD 4 Hz bypass 0.1/0.5 load 200
    power_w: 1.1158771286202225
    ride: 0.9741021978554825
  - rule: skyhook-ADD 4 Hz bypass 0.1/1 load 200
    power_w: 0.7831901002078855
    ride: 0.9133900229703412
  - rule: skyhook-ADD 4 Hz bypass 0.25/0.5 load 200
    power_w: 0.7364642858645111
    ride: 0.9655648304814785
  - rule: skyhook-ADD 4 Hz bypass 0.25/1 load 200
    power_w: 0.49603340491191644
    ride: 0.9006205558997679
  - rule: skyhook bypass 0/1 load 20
    power_w: 1.387691416762592
    ride: 1.278647402237229
  - rule: skyhook bypass 0.25/1 load 20
    power_w: 0.3530291134753823
    ride: 0.9955415443794591
  - rule: skyhook bypass 0/0.5 load 20
    power_w: 1.8166003834603923
    ride: 1.3522940378481159
  - rule: skyhook bypass 0.25/0.5 load 20
    power_w: 0.42704978143855654
    ride: 1.029152716994845
  - rule: skyhook bypass 0/1 load 200
    power_w: 2.6186828994931575
    ride: 1.1956680476452637
  - rule: skyhook bypass 0.25/1 load 200
    power_w: 0.7661386748934649
    ride: 0.9888698327396495
  - rule: skyhook bypass 0/0.5 load 200
    power_w: 3.0112969234160722
    ride: 1.2320388263556836
  - rule: skyhook bypass 0.25/0.5 load 200
    power_w: 0.9025533586126621
    ride: 1.0188825685811906
  - rule: skyhook bypass 0/1 load 500
    power_w: 2.2879818720607883
    ride: 1.1702871314182586
  - rule: skyhook bypass 0.25/1 load 500
    power_w: 0.6995929533250714
    ride: 0.9884132055504241
  - rule: skyhook bypass 0/0.5 load 500
    power_w: 2.5703697511818713
    ride: 1.2071582731464057
  - rule: skyhook bypass 0.25/0.5 load 500
    power_w: 0.814911515436437
    ride: 1.0177356142373446
  - rule: groundhook bypass 0/1 load 20
    power_w: 2.747836944832182
    ride: 1.773135399434066
  - rule: groundhook bypass 0.25/1 load 20
    power_w: 0.40752734491253123
    ride: 1.1562361817144522
  - rule: groundhook bypass 0/0.5 load 20
    power_w: 3.170947089630937
    ride: 1.788942460715427
  - rule: groundhook bypass 0.25/0.5 load 20
    power_w: 0.4270359754233219
    ride: 1.1447890246867196
  - rule: groundhook bypass 0/1 load 200
    power_w: 4.879981228342863
    ride: 1.5226243257119505
  - rule: groundhook bypass 0.25/1 load 200
    power_w: 1.0621992584548543
    ride: 1.124309911377768
  - rule: groundhook bypass 0/0.5 load 200
    power_w: 5.114814895187749
    ride: 1.524389857932239
  - rule: groundhook bypass 0.25/0.5 load 200
    power_w: 1.093991579941954
    ride: 1.1148839489057782
  - rule: groundhook bypass 0/1 load 500
    power_w: 3.591439078741518
    ride: 1.4374232034669263
  - rule: groundhook bypass 0.25/1 load 500
    power_w: 0.9495072490878523
    ride: 1.1120146912185211
  - rule: groundhook bypass 0/0.5 load 500
    power_w: 3.676272925491291
    ride: 1.4298213783817821
  - rule: groundhook bypass 0.25/0.5 load 500
    power_w: 0.9751837323560316
    ride: 1.1043924068063122
  - rule: fixed load=50 bypass=0
    power_w: 8.16613843058864
    ride: 1.8220131469423617
  - rule: fixed load=50 bypass=0.02
    power_w: 5.949430822566492
    ride: 1.7176565965094697
  - rule: fixed load=50 bypass=0.05
    power_w: 3.958640444716847
    ride: 1.589643670876228
  - rule: fixed load=50 bypass=0.1
    power_w: 2.2461704263210502
    ride: 1.4131559500292252
  - rule: fixed load=50 bypass=0.15
    power_w: 1.4278503790548747
    ride: 1.2783010522616711
  - rule: fixed load=50 bypass=0.25
    power_w: 0.7175431435908083
    ride: 1.1226916706795764
  - rule: fixed load=50 bypass=0.5
    power_w: 0.22717508646845366
    ride: 1.025325433840357
  - rule: fixed load=50 bypass=1
    power_w: 0.05816992214861868
    ride: 1.039624557014887
  - rule: fixed load=200 bypass=0
    power_w: 6.2776159286419135
    ride: 1.5331682064864984
  - rule: fixed load=200 bypass=0.02
    power_w: 5.24299829509189
    ride: 1.4823929834243776
  - rule: fixed load=200 bypass=0.05
    power_w: 4.07677004001317
    ride: 1.411692565248578
  - rule: fixed load=200 bypass=0.1
    power_w: 2.7765364416052543
    ride: 1.300670389806709
  - rule: fixed load=200 bypass=0.15
    power_w: 1.9759456501761052
    ride: 1.2116099147462618
  - rule: fixed load=200 bypass=0.25
    power_w: 1.12721493693779
    ride: 1.1047348881172527
  - rule: fixed load=200 bypass=0.5
    power_w: 0.38764990187064147
    ride: 1.0280692236587399
  - rule: fixed load=200 bypass=1
    power_w: 0.08963822619263313
    ride: 1.0410452811702915
  - rule: fixed load=500 bypass=0
    power_w: 4.136141952930362
    ride: 1.4227814074248517
  - rule: fixed load=500 bypass=0.02
    power_w: 3.598179278630777
    ride: 1.386051873197234
  - rule: fixed load=500 bypass=0.05
    power_w: 2.956896188243597
    ride: 1.3312452066089018
  - rule: fixed load=500 bypass=0.1
    power_w: 2.1573517358383545
    ride: 1.2460019420181174
  - rule: fixed load=500 bypass=0.15
    power_w: 1.62934886201376
    ride: 1.1801506163343254
  - rule: fixed load=500 bypass=0.25
    power_w: 1.002411988990441
    ride: 1.0961971416804661
  - rule: fixed load=500 bypass=0.5
    power_w: 0.37710984128979647
    ride: 1.0310494481620014
  - rule: fixed load=500 bypass=1
    power_w: 0.09012716458725284
    ride: 1.0425211911098902
  passive_accel_mps2: 0.41933139836176636
  best_ride: 0.9862013612227706
  best_within_limit: true
versions:
  rhes_gym: 0.5.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 191.1
trained_timesteps: 1003520
best_eval_reward: -839.0157646530392
best_eval_score: 1.4494113381598426
shipped_from:
  run: runs/ride_limit/ppo/B_1.00_s4
  model: best_model.zip
