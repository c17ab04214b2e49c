gaitsim: 0.1.0 (git 0b97101827)
scenario: inputs/scenarios/ong2019/unilateral/pf_contract_moderate_right.yaml
inputs_digest: 5c7adedbfb45ba78
settings:
  runs: 3
  max_generations: 300
  max_sets: 1
  min_improvement: 0.05
  lambda: 16
  mu: 8
  seed: 1
  seeding:
    mean: mean
    std: file
    std_factor: 30.0
    std_offset: 0.0
  restart_std: previous
  active_cma: false
