scenario: sol_weak_severe
scenario_file: scenarios/ong2019/deficits/sol_weak_severe.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 37.20025576523899
speed_m_s: 1.240008525508204
steps: 45
initial_com_height_m: 0.964677958205763
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 7.258747654842857
  cost_of_transport: {value: 6.851699537598856, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 0.5984070148757865, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.3888296553562696, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 19158.32720881561
  step_speeds_m_s: [1.3741, 1.1949, 1.1895, 1.2170, 1.2530, 1.2398, 1.2430, 1.2300, 1.2123, 1.2457, 1.2528, 1.2542, 1.2459, 1.2327, 1.2316, 1.2484, 1.2579, 1.2398, 1.2360, 1.2361, 1.2444, 1.2401, 1.2349, 1.2346, 1.2390, 1.2411, 1.2412, 1.2383, 1.2380, 1.2461, 1.2534, 1.2475, 1.2417, 1.2357, 1.2358, 1.2455, 1.2511, 1.2373, 1.2432, 1.2506, 1.2456, 1.2371, 1.2365, 1.2384, 1.2400, 1.1603]
