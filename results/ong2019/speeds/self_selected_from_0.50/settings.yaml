gaitsim: 0.1.0 (git 1de00a525e)
scenario: inputs/scenarios/ong2019/healthy_self_selected.yaml
inputs_digest: 115e2ec771c08fb9
settings:
  runs: 4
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
