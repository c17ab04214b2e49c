# Ong et al. 2019 deficits at self-selected speed: the healthy self-selected result seeds
# each mild case, mild seeds moderate, moderate seeds severe.
#   gaitsim sweep scenarios/ong2019/deficits.yaml [--dry-run]
name: ong2019_deficits
out: ../../results/ong2019/deficits
optimize: {runs: 2, max_generations: 150, max_sets: 2, min_improvement: 0.05, lambda: 16, mu: 8, seed: 1}
parallel: 2
cases:
  - {name: pf_weak_mild, scenario: deficits/pf_weak_mild.yaml, init: ../../results/ong2019/healthy_self_selected/best.par}
  - {name: pf_weak_moderate, scenario: deficits/pf_weak_moderate.yaml, seed_from: pf_weak_mild}
  - {name: pf_weak_severe, scenario: deficits/pf_weak_severe.yaml, seed_from: pf_weak_moderate}
  - {name: pf_contract_mild, scenario: deficits/pf_contract_mild.yaml, init: ../../results/ong2019/healthy_self_selected/best.par}
  - {name: pf_contract_moderate, scenario: deficits/pf_contract_moderate.yaml, seed_from: pf_contract_mild}
  - {name: pf_contract_severe, scenario: deficits/pf_contract_severe.yaml, seed_from: pf_contract_moderate}
  - {name: sol_weak_mild, scenario: deficits/sol_weak_mild.yaml, init: ../../results/ong2019/healthy_self_selected/best.par}
  - {name: sol_weak_moderate, scenario: deficits/sol_weak_moderate.yaml, seed_from: sol_weak_mild}
  - {name: sol_weak_severe, scenario: deficits/sol_weak_severe.yaml, seed_from: sol_weak_moderate}
  - {name: sol_contract_mild, scenario: deficits/sol_contract_mild.yaml, init: ../../results/ong2019/healthy_self_selected/best.par}
  - {name: sol_contract_moderate, scenario: deficits/sol_contract_moderate.yaml, seed_from: sol_contract_mild}
  - {name: sol_contract_severe, scenario: deficits/sol_contract_severe.yaml, seed_from: sol_contract_moderate}
  - {name: gas_weak_mild, scenario: deficits/gas_weak_mild.yaml, init: ../../results/ong2019/healthy_self_selected/best.par}
  - {name: gas_weak_moderate, scenario: deficits/gas_weak_moderate.yaml, seed_from: gas_weak_mild}
  - {name: gas_weak_severe, scenario: deficits/gas_weak_severe.yaml, seed_from: gas_weak_moderate}
  - {name: gas_contract_mild, scenario: deficits/gas_contract_mild.yaml, init: ../../results/ong2019/healthy_self_selected/best.par}
  - {name: gas_contract_moderate, scenario: deficits/gas_contract_moderate.yaml, seed_from: gas_contract_mild}
  - {name: gas_contract_severe, scenario: deficits/gas_contract_severe.yaml, seed_from: gas_contract_moderate}
