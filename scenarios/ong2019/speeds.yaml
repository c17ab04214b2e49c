# Ong et al. 2019 prescribed speeds and self-selected speed from three seeds.
#   gaitsim sweep scenarios/ong2019/speeds.yaml [--dry-run]
name: ong2019_speeds
out: ../../results/ong2019/speeds
optimize: {runs: 4, max_generations: 150, max_sets: 2, min_improvement: 0.05, lambda: 16, mu: 8, seed: 1}
parallel: 2
cases:
  - {name: speed_1.25, scenario: speed_1.25.yaml, init: init/healthy.par}
  - {name: speed_1.00, scenario: speed_1.00.yaml, seed_from: speed_1.25}
  - {name: speed_1.50, scenario: speed_1.50.yaml, seed_from: speed_1.25}
  - {name: speed_0.75, scenario: speed_0.75.yaml, seed_from: speed_1.00}
  - {name: speed_1.75, scenario: speed_1.75.yaml, seed_from: speed_1.50}
  - {name: speed_0.50, scenario: speed_0.50.yaml, seed_from: speed_0.75}
  - {name: speed_2.00, scenario: speed_2.00.yaml, seed_from: speed_1.75}
  - {name: self_selected_from_0.50, scenario: healthy_self_selected.yaml, seed_from: speed_0.50}
  - {name: self_selected_from_1.25, scenario: healthy_self_selected.yaml, seed_from: speed_1.25}
  - {name: self_selected_from_2.00, scenario: healthy_self_selected.yaml, seed_from: speed_2.00}
