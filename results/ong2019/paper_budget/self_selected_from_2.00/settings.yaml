gaitsim: 0.1.0 (git b30b6139ad)
scenario: inputs/scenarios/ong2019/healthy_self_selected.yaml
inputs_digest: a8e173919a9b6562
settings:
  runs: 10
  max_generations: 500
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
