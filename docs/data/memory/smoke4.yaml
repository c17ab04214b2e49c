# the CI smoke scenario with 4 s rollouts, so that a case's gait has full cycles to analyse
base: ../../../scenarios/smoke.yaml
name: smoke4
simulation: {duration: 4, step: 0.002, control_step: 0.002, measure_step: 0.01, fall_height: 0.8}
