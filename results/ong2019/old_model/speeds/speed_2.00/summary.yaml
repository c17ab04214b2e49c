gaitsim: 0.1.0 (git 989463af9c)
scenario: speed_2.00
scenario_file: scenarios/ong2019/speed_2.00.yaml
model: ong2019
parameters: best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 19.767550128778737
speed_m_s: 1.976755012877872
steps: 19
initial_com_height_m: 0.9878584420961899
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 16.638304596900877
  cost_of_transport: {value: 6.043767435473073, weight: 1, unit: J/(kg m)}
  speed: {value: 0.0004652893167905736, weight: 10000}
  ligament_injury: {value: 55.92124372386824, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.3980784845409786, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 8979.950521362605
  step_speeds_m_s: [1.9736, 1.9674, 1.9849, 1.9543, 1.9943, 1.9726, 1.9863, 1.9740, 1.9812, 1.9729, 1.9913, 1.9860, 1.9769, 1.9844, 1.9676, 1.9864, 1.9929, 1.9551, 1.9774, 1.9325]
