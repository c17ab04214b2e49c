scenario: gas_contract_severe
scenario_file: scenarios/ong2019/deficits/gas_contract_severe.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 41.47493024098388
speed_m_s: 1.3824976746997275
steps: 47
initial_com_height_m: 0.9668668569218037
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.035239090397485
  cost_of_transport: {value: 4.916434910887375, weight: 1, unit: J/(kg m)}
  speed: {value: 0.0000000000001915134717478395, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.4752167103799004, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 15326.723009905347
  step_speeds_m_s: [1.3156, 1.3001, 1.3247, 1.3388, 1.3568, 1.3866, 1.4163, 1.4016, 1.3835, 1.3760, 1.3700, 1.3754, 1.3874, 1.3936, 1.3879, 1.3875, 1.3884, 1.3927, 1.4018, 1.4039, 1.4127, 1.4086, 1.3917, 1.3799, 1.3751, 1.3750, 1.3804, 1.3915, 1.3941, 1.3885, 1.3816, 1.3860, 1.4051, 1.4155, 1.4179, 1.4051, 1.3874, 1.3812, 1.3802, 1.3816, 1.3743, 1.3510, 1.3432, 1.3552, 1.3773, 1.4121, 1.4228, 1.6580]
