# Ong et al. 2019 deficits at self-selected speed with the paper's own budget: no
# `optimize:` block, so every case runs its scenario's protocol (healthy_self_selected.yaml:
# 10 runs x 1500 generations, lambda 16, mu 8, up to 3 sets). deficits.yaml is the same sweep
# at a workstation's budget. Meant for a cluster (docs/optimization.md, "On a Slurm cluster"):
#   gaitsim sweep scenarios/ong2019/deficits_paper.yaml --slurm --cpus-per-task 10 --time 12:00:00
name: ong2019_deficits_paper
out: ../../results/ong2019/deficits_paper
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
