gaitsim: 0.1.0 (git 9c5a4c1ee1)
scenario: healthy_self_selected
scenario_file: >-
  results/ong2019/paper_budget/healthy_self_selected/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 40.629423176090434
speed_m_s: 1.354314105869681
steps: 49
initial_com_height_m: 0.9602034895853281
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 4.822255882530372
  cost_of_transport:
    value: 4.743170799893962
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.015705857269575258
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.31005798763780845
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 14485.14246543327
  step_speeds_m_s:
  - 1.2503852201815686
  - 1.2665739169870576
  - 1.298330929068495
  - 1.3348077774654556
  - 1.3566314239767285
  - 1.3608929112770827
  - 1.3529231066415295
  - 1.3506811030868615
  - 1.3513394928130464
  - 1.3492413869448052
  - 1.3517718955803177
  - 1.350206216232965
  - 1.348430893748757
  - 1.344563264184605
  - 1.3510374609668152
  - 1.3542561209641621
  - 1.3579126970657769
  - 1.3539892062583891
  - 1.354002689859461
  - 1.3584502824306635
  - 1.362016262702516
  - 1.3618073982815766
  - 1.360394845267306
  - 1.3552505238939123
  - 1.3611659615718694
  - 1.3667195809547423
  - 1.365457533209978
  - 1.3628211325004462
  - 1.3640337896478008
  - 1.3648676455944022
  - 1.3628973786752845
  - 1.364983992443789
  - 1.3637236150043408
  - 1.361576526550224
  - 1.3610632149806279
  - 1.3633631632565977
  - 1.366684392594628
  - 1.3678738721119879
  - 1.3648763412644798
  - 1.3605504220940792
  - 1.3590157516831571
  - 1.3650632653414652
  - 1.3743881740197967
  - 1.371254948579043
  - 1.3595433514044375
  - 1.3551565418470743
  - 1.3588177333423912
  - 1.3643410598055703
  - 1.3701016506693076
convergence:
- set: 1
  run: 0
  best: 5.079496365927123
  generations: 1500
  within_1_percent_at: 1384
- set: 1
  run: 1
  best: 5.109844635331158
  generations: 1500
  within_1_percent_at: 1042
- set: 1
  run: 2
  best: 5.226424990745528
  generations: 1500
  within_1_percent_at: 1051
- set: 1
  run: 3
  best: 5.124575382056302
  generations: 1500
  within_1_percent_at: 989
- set: 1
  run: 4
  best: 5.075098163712013
  generations: 1500
  within_1_percent_at: 1348
- set: 1
  run: 5
  best: 5.2744440636193834
  generations: 1500
  within_1_percent_at: 1222
- set: 1
  run: 6
  best: 5.202289652011958
  generations: 1500
  within_1_percent_at: 1195
- set: 1
  run: 7
  best: 4.991548006923456
  generations: 1500
  within_1_percent_at: 1286
- set: 1
  run: 8
  best: 5.174426304229344
  generations: 1500
  within_1_percent_at: 967
- set: 1
  run: 9
  best: 4.8484126758324955
  generations: 1500
  within_1_percent_at: 1123
- set: 2
  run: 0
  best: 4.826494190804578
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 1
  best: 4.833336879591416
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 2
  best: 4.822255882530372
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 3
  best: 4.826908272245815
  generations: 1500
  within_1_percent_at: 2
- set: 2
  run: 4
  best: 4.823673637921587
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 5
  best: 4.833867910558783
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 6
  best: 4.833352797281346
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 7
  best: 4.829434840832823
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 8
  best: 4.826524574940908
  generations: 1500
  within_1_percent_at: 1
- set: 2
  run: 9
  best: 4.8272106702986415
  generations: 1500
  within_1_percent_at: 1
spread:
  set: 2
  runs: 10
  analysed: 10
  J:
    "n": 10
    mean: 4.828305965700627
    sd: 0.004091471625947583
    min: 4.822255882530372
    max: 4.833867910558783
  measures:
  - measure: speed
    unit: m/s
    best: 1.3590615043059788
    runs:
      "n": 10
      mean: 1.362252290396424
      sd: 0.005773079940934872
      min: 1.352746231018624
      max: 1.3708023843664447
  - measure: stance
    unit: "% cycle"
    best: 58.88135524597589
    runs:
      "n": 10
      mean: 58.77369983604375
      sd: 0.1350203302665286
      min: 58.573406587076526
      max: 58.948759504771736
  - measure: step_length
    unit: m
    best: 0.8363170486148548
    runs:
      "n": 10
      mean: 0.8377322203398879
      sd: 0.003424621834514967
      min: 0.8320337373430825
      max: 0.8430521527184787
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 1.2802862133828057
    runs:
      "n": 10
      mean: 1.2820189157222193
      sd: 0.005047845043567977
      min: 1.2744638311632743
      max: 1.290285780791777
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: 6.258607445341295
    runs:
      "n": 10
      mean: 7.024527146674609
      sd: 0.30627087094552163
      min: 6.258607445341295
      max: 7.337456181114252
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 23.389571429524207
    runs:
      "n": 10
      mean: 24.048633666955595
      sd: 0.5827816530531243
      min: 23.265356423927667
      max: 24.89491230482821
