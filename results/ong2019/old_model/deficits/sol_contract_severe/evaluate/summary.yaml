scenario: sol_contract_severe
scenario_file: results/ong2019/deficits/sol_contract_severe/inputs/scenarios/ong2019/deficits/sol_contract_severe.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 37.418095941672064
speed_m_s: 1.2472698647226412
steps: 45
initial_com_height_m: 0.9656766989303655
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 4.888501588970948
  cost_of_transport: {value: 4.813847130560062, weight: 1, unit: J/(kg m)}
  speed: {value: 0.000000000000191402449445377, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.29861782598744535, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 13539.023107464098
  step_speeds_m_s: [1.2322, 1.2205, 1.2111, 1.2130, 1.2399, 1.2715, 1.2869, 1.2680, 1.2260, 1.2105, 1.2290, 1.2611, 1.2828, 1.2790, 1.2495, 1.2214, 1.2226, 1.2461, 1.2720, 1.2792, 1.2591, 1.2334, 1.2221, 1.2327, 1.2611, 1.2825, 1.2797, 1.2536, 1.2238, 1.2185, 1.2368, 1.2587, 1.2727, 1.2733, 1.2570, 1.2358, 1.2282, 1.2370, 1.2571, 1.2740, 1.2751, 1.2536, 1.2253, 1.2167, 1.2361, 1.2819]
