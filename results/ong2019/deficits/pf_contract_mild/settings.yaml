gaitsim: 0.1.0 (git dee55b3e3e)
scenario: inputs/scenarios/ong2019/deficits/pf_contract_mild.yaml
inputs_digest: 041cf1d97ad183a4
settings:
  runs: 2
  max_generations: 150
  max_sets: 2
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
