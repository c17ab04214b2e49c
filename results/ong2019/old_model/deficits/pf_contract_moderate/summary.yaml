scenario: pf_contract_moderate
scenario_file: scenarios/ong2019/deficits/pf_contract_moderate.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 39.48264495025391
speed_m_s: 1.316088165008716
steps: 46
initial_com_height_m: 0.969818722312759
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.227617511680157
  cost_of_transport: {value: 5.043064381339872, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019162449405030202, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.7382125136961603, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 14966.288117691285
  step_speeds_m_s: [1.3739, 1.2676, 1.2582, 1.2620, 1.2727, 1.3089, 1.3419, 1.3657, 1.3807, 1.3806, 1.3259, 1.2743, 1.2637, 1.2936, 1.3199, 1.3366, 1.3161, 1.2917, 1.3045, 1.3233, 1.3234, 1.2975, 1.2988, 1.3022, 1.3158, 1.3200, 1.3252, 1.3274, 1.3175, 1.3112, 1.3241, 1.3301, 1.3295, 1.3287, 1.3234, 1.3270, 1.3207, 1.3171, 1.3141, 1.3178, 1.3314, 1.3254, 1.3226, 1.3194, 1.3145, 1.3094, 1.5059]
