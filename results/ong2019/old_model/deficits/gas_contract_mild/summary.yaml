scenario: gas_contract_mild
scenario_file: scenarios/ong2019/deficits/gas_contract_mild.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 36.48297133567262
speed_m_s: 1.2160990445226538
steps: 43
initial_com_height_m: 0.9600534190702891
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.547670154757462
  cost_of_transport: {value: 5.401020922474809, weight: 1, unit: J/(kg m)}
  speed: {value: 0.0000000000001915134717478395, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.5865969214700711, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 14810.830517331815
  step_speeds_m_s: [1.3910, 1.1857, 1.1852, 1.2170, 1.1936, 1.2086, 1.2217, 1.2396, 1.2569, 1.2156, 1.2117, 1.1959, 1.1991, 1.2091, 1.2288, 1.2551, 1.2215, 1.2137, 1.2028, 1.2147, 1.2329, 1.1981, 1.1982, 1.1950, 1.2159, 1.2550, 1.2382, 1.2328, 1.2042, 1.2023, 1.2089, 1.2298, 1.2588, 1.2246, 1.2183, 1.1992, 1.2055, 1.2270, 1.1975, 1.2062, 1.2122, 1.1655, 1.1753, 1.1728]
