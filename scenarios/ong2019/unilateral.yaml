# The six plantarflexor deficits of Ong et al. 2019 on the right soleus and gastrocnemius only,
# self-selected speed, per-leg controller (each leg its own reflex gains and thresholds).
# The healthy self-selected result at the paper's budget seeds each mild case (its parameters copied to both legs),
# mild seeds moderate, moderate seeds severe, as the paper chains severity.
#   gaitsim sweep scenarios/ong2019/unilateral.yaml [--dry-run]
name: ong2019_unilateral
out: ../../results/ong2019/unilateral
optimize: {runs: 3, max_generations: 300, max_sets: 1, lambda: 16, mu: 8, seed: 1}
parallel: 2
cases:
  - {name: pf_weak_mild_right, scenario: unilateral/pf_weak_mild_right.yaml, init: ../../results/ong2019/paper_budget/healthy_self_selected/best.par}
  - {name: pf_weak_moderate_right, scenario: unilateral/pf_weak_moderate_right.yaml, seed_from: pf_weak_mild_right}
  - {name: pf_weak_severe_right, scenario: unilateral/pf_weak_severe_right.yaml, seed_from: pf_weak_moderate_right}
  - {name: pf_contract_mild_right, scenario: unilateral/pf_contract_mild_right.yaml, init: ../../results/ong2019/paper_budget/healthy_self_selected/best.par}
  - {name: pf_contract_moderate_right, scenario: unilateral/pf_contract_moderate_right.yaml, seed_from: pf_contract_mild_right}
  - {name: pf_contract_severe_right, scenario: unilateral/pf_contract_severe_right.yaml, seed_from: pf_contract_moderate_right}
