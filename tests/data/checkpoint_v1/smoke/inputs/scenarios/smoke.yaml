# CI smoke optimization: the Ong 2019 model and controller, 2 s rollouts, a few generations.
# Checks that the whole chain (scenario, rollouts in parallel, CMA-ES, checkpoints, result
# files) works; it does not produce a gait.
#   gaitsim optimize scenarios/smoke.yaml --out DIR
name: smoke
model: ../models/ong2019.yaml
initial_state:
  # Ong et al.'s published initial state (OpenSim storage file, SCONE's state_init_file)
  file: ong2019/published/import/initializations/f0918_init_walk_20170205.sto
  # SCONE's initial_state_offset on 7 angles and 9 speeds (published ModelAndIntegrationSettings.scone)
  offset: "0~0.01<-0.5,0.5>"
  offset_exclude: "*_tx;*_ty;lumbar*"
  ground_load: 0.5   # SCONE's initial_load: the ground carries half the body weight
  scone: true        # SCONE's initialisation (docs/scone.md)
simulation:
  duration: 2
  # 2 ms: J within 0.6 % of the converged rollout (step study, docs/engine.md); the control
  # interval must then be 2 ms too (published fixed_control_step_size 1 ms; effect on J 0.02 %)
  step: 0.002
  control_step: 0.002
  # the objective's integrals sampled every 10 ms (SCONE's fixed_measure_step_size): J within
  # 0.06 % of sampling every step, the gait unchanged (docs/objective.md)
  measure_step: 0.01
  fall_height: 0.8
controller:
  include: ong2019/controller.yaml
objective:
  speed: {weight: 10000, min: 0.75}
optimizer:
  lambda: 16
  mu: 8
  runs: 2
  max_generations: 5
  max_sets: 1
  seed: 1
