scenario: gas_weak_moderate
scenario_file: scenarios/ong2019/deficits/gas_weak_moderate.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 36.9739716899731
speed_m_s: 1.2324657229993394
steps: 43
initial_com_height_m: 0.9807752757276653
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 7.15246608934002
  cost_of_transport: {value: 6.772741611839734, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019162449405030202, weight: 10000}
  ligament_injury: {value: 0.3647408842426199, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.3730015486391152, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 18822.355081254478
  step_speeds_m_s: [1.2516, 1.0631, 1.1873, 1.2108, 1.2253, 1.2430, 1.2411, 1.2349, 1.2382, 1.2351, 1.2376, 1.2402, 1.2404, 1.2386, 1.2416, 1.2465, 1.2416, 1.2438, 1.2308, 1.2435, 1.2322, 1.2436, 1.2459, 1.2420, 1.2332, 1.2381, 1.2405, 1.2440, 1.2366, 1.2409, 1.2428, 1.2454, 1.2418, 1.2355, 1.2303, 1.2319, 1.2332, 1.2392, 1.2453, 1.2498, 1.2328, 1.2426, 1.2466, 1.1678]
