scenario: gas_contract_moderate
scenario_file: scenarios/ong2019/deficits/gas_contract_moderate.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 36.55860851738548
speed_m_s: 1.2186202839130829
steps: 44
initial_com_height_m: 0.9659913851906337
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.081004253908024
  cost_of_transport: {value: 5.036554634181576, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019195756095768957, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.1777984712274859, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 13840.014890097762
  step_speeds_m_s: [1.1355, 1.0997, 1.1106, 1.1115, 1.1356, 1.1732, 1.2423, 1.2693, 1.2833, 1.2505, 1.2144, 1.1785, 1.1543, 1.1457, 1.1476, 1.1636, 1.2003, 1.2120, 1.2344, 1.2460, 1.2525, 1.2549, 1.2470, 1.2422, 1.2369, 1.2380, 1.2438, 1.2418, 1.2518, 1.2533, 1.2523, 1.2521, 1.2439, 1.2414, 1.2456, 1.2479, 1.2625, 1.2657, 1.2544, 1.2430, 1.2363, 1.2368, 1.2391, 1.2522, 1.2571]
