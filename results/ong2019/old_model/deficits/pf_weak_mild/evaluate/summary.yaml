scenario: pf_weak_mild
scenario_file: results/ong2019/deficits/pf_weak_mild/inputs/scenarios/ong2019/deficits/pf_weak_mild.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 25.942905413927598
speed_m_s: 0.8647635137977523
steps: 44
initial_com_height_m: 0.9744533151387182
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 94.03857465704417
  cost_of_transport: {value: 6.790522605656687, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 870.7531871086002, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.6909333544403768, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 13241.438330007875
  step_speeds_m_s: [1.2466, 1.0082, 0.9811, 0.9844, 0.9483, 0.9029, 0.8599, 0.8471, 0.8319, 0.8143, 0.7980, 0.8359, 0.8841, 0.8662, 0.8624, 0.8655, 0.8609, 0.8586, 0.8522, 0.8502, 0.8557, 0.8473, 0.8495, 0.8547, 0.8480, 0.8447, 0.8481, 0.8472, 0.8424, 0.8644, 0.8618, 0.8650, 0.8582, 0.8492, 0.8398, 0.8492, 0.8421, 0.8601, 0.8620, 0.8563, 0.8586, 0.8549, 0.8516, 0.8530, 0.8947]
