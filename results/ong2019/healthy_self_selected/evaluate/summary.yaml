scenario: healthy_self_selected
scenario_file: results/ong2019/healthy_self_selected/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 46.397913817980616
speed_m_s: 1.5465971272663168
steps: 48
initial_com_height_m: 0.9808574791351674
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 8.108931130896343
  cost_of_transport: {value: 7.630229034307276, weight: 1, unit: J/(kg m)}
  speed: {value: 0.000000000000191402449445377, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.914808378700169, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 26610.27598221849
  step_speeds_m_s: [1.3381, 1.3384, 1.4729, 1.5381, 1.5835, 1.5689, 1.5473, 1.5524, 1.5533, 1.5693, 1.5993, 1.5802, 1.5679, 1.5449, 1.5454, 1.5519, 1.5742, 1.5853, 1.5573, 1.5347, 1.5345, 1.5460, 1.5513, 1.5817, 1.5657, 1.5402, 1.5076, 1.4805, 1.4895, 1.5524, 1.5971, 1.5749, 1.5671, 1.5428, 1.5178, 1.5327, 1.5524, 1.5617, 1.5723, 1.5854, 1.5712, 1.5536, 1.5673, 1.5780, 1.5609, 1.5732, 1.5692, 1.6010, 1.5114]
