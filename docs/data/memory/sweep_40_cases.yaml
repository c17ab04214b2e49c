# 40 cases of the smoke scenario (4 s) for the memory curve (docs/optimization.md)
name: memory_sweep
out: /tmp/gaitsim_memory_sweep
optimize: {runs: 1, max_generations: 40, max_sets: 1, lambda: 8, mu: 4, seed: 1}
cases:
  - {name: c00, scenario: smoke4.yaml}
  - {name: c01, scenario: smoke4.yaml, seed_from: c00}
  - {name: c02, scenario: smoke4.yaml, seed_from: c01}
  - {name: c03, scenario: smoke4.yaml, seed_from: c02}
  - {name: c04, scenario: smoke4.yaml, seed_from: c03}
  - {name: c05, scenario: smoke4.yaml}
  - {name: c06, scenario: smoke4.yaml, seed_from: c05}
  - {name: c07, scenario: smoke4.yaml, seed_from: c06}
  - {name: c08, scenario: smoke4.yaml, seed_from: c07}
  - {name: c09, scenario: smoke4.yaml, seed_from: c08}
  - {name: c10, scenario: smoke4.yaml}
  - {name: c11, scenario: smoke4.yaml, seed_from: c10}
  - {name: c12, scenario: smoke4.yaml, seed_from: c11}
  - {name: c13, scenario: smoke4.yaml, seed_from: c12}
  - {name: c14, scenario: smoke4.yaml, seed_from: c13}
  - {name: c15, scenario: smoke4.yaml}
  - {name: c16, scenario: smoke4.yaml, seed_from: c15}
  - {name: c17, scenario: smoke4.yaml, seed_from: c16}
  - {name: c18, scenario: smoke4.yaml, seed_from: c17}
  - {name: c19, scenario: smoke4.yaml, seed_from: c18}
  - {name: c20, scenario: smoke4.yaml}
  - {name: c21, scenario: smoke4.yaml, seed_from: c20}
  - {name: c22, scenario: smoke4.yaml, seed_from: c21}
  - {name: c23, scenario: smoke4.yaml, seed_from: c22}
  - {name: c24, scenario: smoke4.yaml, seed_from: c23}
  - {name: c25, scenario: smoke4.yaml}
  - {name: c26, scenario: smoke4.yaml, seed_from: c25}
  - {name: c27, scenario: smoke4.yaml, seed_from: c26}
  - {name: c28, scenario: smoke4.yaml, seed_from: c27}
  - {name: c29, scenario: smoke4.yaml, seed_from: c28}
  - {name: c30, scenario: smoke4.yaml}
  - {name: c31, scenario: smoke4.yaml, seed_from: c30}
  - {name: c32, scenario: smoke4.yaml, seed_from: c31}
  - {name: c33, scenario: smoke4.yaml, seed_from: c32}
  - {name: c34, scenario: smoke4.yaml, seed_from: c33}
  - {name: c35, scenario: smoke4.yaml}
  - {name: c36, scenario: smoke4.yaml, seed_from: c35}
  - {name: c37, scenario: smoke4.yaml, seed_from: c36}
  - {name: c38, scenario: smoke4.yaml, seed_from: c37}
  - {name: c39, scenario: smoke4.yaml, seed_from: c38}
