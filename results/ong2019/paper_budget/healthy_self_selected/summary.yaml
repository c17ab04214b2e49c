gaitsim: 0.1.0 (git c691e19217)
scenario: healthy_self_selected
scenario_file: >-
  results/ong2019/paper_budget/healthy_self_selected/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 40.892362808960655
speed_m_s: 1.3630787602986885
steps: 49
initial_com_height_m: 0.9601955540565967
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 4.8484126758324955
  cost_of_transport:
    value: 4.767924095103623
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.011172974538252231
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.3174851331001917
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 14654.968484539952
  step_speeds_m_s:
  - 1.2495671975076137
  - 1.262955035453846
  - 1.2943362842634818
  - 1.330365296276702
  - 1.365524925790901
  - 1.3782068295092458
  - 1.365849778925905
  - 1.35334363989447
  - 1.3547518911048841
  - 1.3537760537803842
  - 1.3606846465474978
  - 1.3694959999369016
  - 1.373027837899415
  - 1.37305305353788
  - 1.374059480386287
  - 1.3740732787979133
  - 1.376832577673298
  - 1.3791935193527385
  - 1.3708269194628038
  - 1.3623991583523922
  - 1.3709727230910107
  - 1.3827165608234286
  - 1.3789926619276571
  - 1.372469668743028
  - 1.3637076665203671
  - 1.362265249077137
  - 1.3662854458794509
  - 1.3757233984229262
  - 1.3785036958287782
  - 1.3710879842633183
  - 1.3638727741751433
  - 1.3617203717070208
  - 1.35449216148538
  - 1.3637411277435922
  - 1.3730727218218104
  - 1.379498919799054
  - 1.3758603387066657
  - 1.3612099285412185
  - 1.3508251553219983
  - 1.3601270316759198
  - 1.3665670299138801
  - 1.3772127105905652
  - 1.3743932826535328
  - 1.3720891858285778
  - 1.3720878158634975
  - 1.3744670630001983
  - 1.3814571319173192
  - 1.3762500380058023
  - 1.370148144727304
  - 1.5266770863840375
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
