# Ong et al. 2019: healthy model, self-selected speed, 30 s, minimum speed 0.75 m/s.
# 90 design variables: 74 controller parameters (controller.yaml, the published controller) and 16 initial-state
# offsets. Optimized result: results/ong2019/healthy_self_selected/ (see its README).
name: healthy_self_selected
model: ../../models/ong2019.yaml
initial_state:
  # Ong et al.'s published initial state (OpenSim storage file, SCONE's state_init_file)
  file: published/import/initializations/f0918_init_walk_20170205.sto
  # SCONE's initial_state_offset on 7 angles and 9 speeds (published ModelAndIntegrationSettings.scone)
  offset: "0~0.01<-0.5,0.5>"
  offset_exclude: "*_tx;*_ty;lumbar*"
  ground_load: 0.5   # SCONE's initial_load: the ground carries half the body weight
  scone: true        # SCONE's initialisation (docs/scone.md)
simulation:
  duration: 30
  # 2 ms: J within 0.6 % of the converged rollout (step study, docs/engine.md); the control
  # interval must then be 2 ms too (published fixed_control_step_size 1 ms; effect on J 0.02 %)
  step: 0.002
  control_step: 0.002
  # the objective's integrals sampled every 10 ms (SCONE's fixed_measure_step_size): J within
  # 0.06 % of sampling every step, the gait unchanged (docs/objective.md)
  measure_step: 0.01
  fall_height: 0.8
controller:
  include: controller.yaml
objective:  # Ong 2019 eq. 6-12 (docs/objective.md)
  cost_of_transport: {weight: 1}
  speed: {weight: 10000, min: 0.75}          # self-selected: v_min 0.75 m/s, no upper limit
  ligament_injury: {weight: 0.1}
  head_acceleration: {weight: 0.25, limit_x: 0.25, limit_y: 0.5}   # limits in g
optimizer:  # Ong 2019: 10 runs x 1500 generations, lambda 16, mu 8
  lambda: 16
  mu: 8
  runs: 10
  max_generations: 1500
  max_sets: 3
  min_improvement: 0.05
  seed: 1
