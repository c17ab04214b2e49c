# CI smoke optimization: the Ong 2019 model and controller, 2 s rollouts, a few generations.
# Checks that the whole chain (scenario, rollouts in parallel, CMA-ES, checkpoints, result
# files) works; it does not produce a gait.
#   gaitsim optimize scenarios/smoke.yaml --out DIR
name: smoke
model: ../models/ong2019.yaml
initial_state:
  file: scone/init/InitStateH0918Gait10ActA.yaml
  offset: "0~0.02<-0.5,0.5>"
  speed_offset: "0~0.1<-2,2>"
  offset_exclude: "pelvis_tx;pelvis_ty"
  ground_load: 0.5
simulation:
  duration: 2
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
