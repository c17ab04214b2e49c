scenario: sol_contract_mild
scenario_file: results/ong2019/deficits/sol_contract_mild/inputs/scenarios/ong2019/deficits/sol_contract_mild.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 40.477238297127435
speed_m_s: 1.349241276571173
steps: 43
initial_com_height_m: 0.9780820468887608
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.353710876867919
  cost_of_transport: {value: 5.201111679246319, weight: 1, unit: J/(kg m)}
  speed: {value: 0.0000000000001915134717478395, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.610396782825864, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 15824.150448237586
  step_speeds_m_s: [1.0780, 1.2366, 1.2879, 1.3328, 1.3333, 1.3789, 1.3753, 1.3617, 1.3907, 1.3532, 1.3623, 1.3420, 1.3746, 1.3250, 1.3414, 1.3695, 1.3575, 1.3725, 1.3834, 1.3339, 1.3451, 1.3790, 1.3499, 1.3642, 1.3466, 1.3798, 1.3431, 1.3538, 1.3786, 1.3515, 1.3736, 1.3532, 1.3730, 1.3749, 1.3670, 1.3969, 1.3456, 1.3533, 1.3371, 1.3722, 1.3308, 1.3485, 1.3706, 1.3305]
