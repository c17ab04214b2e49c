scenario: gas_weak_mild
scenario_file: scenarios/ong2019/deficits/gas_weak_mild.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 26.11987202730275
speed_m_s: 0.8706624009102585
steps: 40
initial_com_height_m: 0.9803114087114273
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 8.753691214261684
  cost_of_transport: {value: 7.360844899658836, weight: 1, unit: J/(kg m)}
  speed: {value: 0.000000000000191402449445377, weight: 10000}
  ligament_injury: {value: 12.810082621725037, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.44735220206528536, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 14451.47121758342
  step_speeds_m_s: [1.2823, 1.1817, 0.8724, 0.7686, 0.7814, 0.7831, 0.8140, 0.8341, 0.8641, 0.8890, 0.9036, 0.8827, 0.8673, 0.8687, 0.8802, 0.8935, 0.9013, 0.8785, 0.8582, 0.8679, 0.8869, 0.9048, 0.8970, 0.8712, 0.8672, 0.8768, 0.8943, 0.9059, 0.8754, 0.8594, 0.8812, 0.8955, 0.9086, 0.8560, 0.8021, 0.8137, 0.8362, 0.8673, 0.8977, 0.9099, 0.9770]
