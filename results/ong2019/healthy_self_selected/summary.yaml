scenario: healthy_self_selected
scenario_file: scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 44.27381564076895
speed_m_s: 1.475793854692581
steps: 47
initial_com_height_m: 0.9802486792682461
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 8.37350237695988
  cost_of_transport: {value: 8.033884004997505, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019162449405030202, weight: 10000}
  ligament_injury: {value: 0.09443886774196264, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.3206979330877324, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 26735.349137851164
  step_speeds_m_s: [1.4265, 1.2883, 1.3550, 1.4613, 1.5268, 1.5864, 1.5794, 1.5354, 1.4660, 1.4233, 1.4278, 1.4516, 1.4843, 1.5072, 1.5116, 1.5104, 1.5152, 1.5115, 1.5044, 1.4955, 1.4880, 1.4791, 1.4738, 1.4636, 1.4464, 1.4274, 1.4203, 1.4572, 1.4836, 1.5059, 1.5045, 1.4879, 1.4668, 1.4500, 1.4641, 1.4837, 1.4981, 1.4992, 1.5022, 1.5063, 1.5088, 1.5008, 1.4822, 1.4670, 1.4561, 1.4525, 1.4599, 1.4702]
