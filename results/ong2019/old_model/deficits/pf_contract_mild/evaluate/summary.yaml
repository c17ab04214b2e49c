scenario: pf_contract_mild
scenario_file: results/ong2019/deficits/pf_contract_mild/inputs/scenarios/ong2019/deficits/pf_contract_mild.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 35.031694896323756
speed_m_s: 1.1677231632110157
steps: 43
initial_com_height_m: 0.9764943686629735
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.371477494091768
  cost_of_transport: {value: 5.289383962347622, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019206858326015208, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.32837411929384164, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 13927.706122502326
  step_speeds_m_s: [1.2739, 1.1424, 1.1191, 1.0551, 1.0779, 1.1387, 1.1612, 1.1740, 1.1667, 1.1724, 1.1751, 1.1782, 1.1715, 1.1663, 1.1744, 1.1803, 1.1834, 1.1946, 1.1999, 1.2056, 1.1968, 1.1848, 1.1818, 1.1826, 1.1888, 1.1965, 1.1975, 1.2031, 1.2043, 1.1905, 1.1792, 1.1660, 1.1430, 1.1219, 1.1155, 1.1154, 1.1164, 1.1126, 1.1276, 1.1587, 1.1910, 1.2192, 1.2478, 1.2544]
