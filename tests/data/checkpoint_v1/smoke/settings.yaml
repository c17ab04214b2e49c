gaitsim: 0.1.0 (git b7e5d77604)
scenario: inputs/scenarios/smoke.yaml
inputs_digest: 252e1cc7a7a1c5f7
settings:
  runs: 2
  max_generations: 5
  max_sets: 1
  min_improvement: 0.05
  lambda: 16
  mu: 8
  seed: 1
  seeding:
    mean: mean
    std: file
    std_factor: 1.0
    std_offset: 0.0
  restart_std: previous
  active_cma: false
