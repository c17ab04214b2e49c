# A three-case chained smoke sweep (a -> b -> c, each seeded from the one before) of the CI
# smoke scenario: a minute of work, for trying the local or the Slurm back end.
#   gaitsim sweep scenarios/smoke_sweep.yaml [--slurm] ; gaitsim sweep scenarios/smoke_sweep.yaml --status
name: smoke_sweep
out: ../results/smoke_sweep
optimize: {runs: 1, max_generations: 10, max_sets: 1, lambda: 8, mu: 4, seed: 1}
cases:
  - {name: a, scenario: smoke.yaml}
  - {name: b, scenario: smoke.yaml, seed_from: a}
  - {name: c, scenario: smoke.yaml, seed_from: b}
