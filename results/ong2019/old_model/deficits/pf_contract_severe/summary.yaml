scenario: pf_contract_severe
scenario_file: scenarios/ong2019/deficits/pf_contract_severe.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 37.428116012097675
speed_m_s: 1.2476038670701615
steps: 44
initial_com_height_m: 0.9639038575491385
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.0339470582648955
  cost_of_transport: {value: 4.9387022644986365, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019162449405030202, weight: 10000}
  ligament_injury: {value: 0.000009596345812066095, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.3809753288617318, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 13893.899802351614
  step_speeds_m_s: [1.1704, 1.0913, 1.1221, 1.1819, 1.2496, 1.3157, 1.3667, 1.3630, 1.2874, 1.2284, 1.2475, 1.2763, 1.2591, 1.2474, 1.2606, 1.2572, 1.2628, 1.2429, 1.2460, 1.2387, 1.2359, 1.2121, 1.2285, 1.2521, 1.2668, 1.2479, 1.2493, 1.2373, 1.2437, 1.2479, 1.2358, 1.2446, 1.2489, 1.2618, 1.2447, 1.2508, 1.2458, 1.2596, 1.2582, 1.2633, 1.2550, 1.2700, 1.2706, 1.2579, 1.2463]
