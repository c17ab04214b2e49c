#!/bin/sh
# Seed inputs for one fuzz target from the repository's own files (docs/fuzzing.md), written
# into fuzz/target/seeds/TARGET (not committed: the minimised corpus in fuzz/corpus/ is).
# usage: fuzz/seed.sh TARGET
set -eu
t=$1
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/fuzz/target/seeds/$t"
rm -rf "$out"; mkdir -p "$out"
cd "$root"
copy() { for f in "$@"; do cp "$f" "$out/$(echo "$f" | tr '/' '_')"; done; }
case $t in
  scone) copy $(git ls-files '*.scone') ;;
  osim) copy $(git ls-files '*.osim') ;;
  par) copy $(git ls-files 'scenarios/*.par' 'tests/*.par') $(git ls-files 'results/*best.par' | head -20) ;;
  sto) copy $(git ls-files '*.sto') ;;
  scenario_yaml) copy $(git ls-files 'scenarios/*.yaml' | grep -v controller) ;;
  model_yaml) copy $(git ls-files 'models/*.yaml') ;;
  checkpoint)
    # the default scenario's checkpoint, cut to its first run (a run holds a 90 x 90 covariance)
    ck=results/ong2019/paper_budget/healthy_self_selected/checkpoint.txt
    awk '/^=== run 1$/ {exit} {print}' "$ck" | sed 's/^best_run .*/best_run 0/' > "$out/healthy_one_run.txt"
    for f in $(git ls-files 'results/*checkpoint.txt' | head -5); do head -c 4000 "$f" > "$out/$(echo "$f" | tr '/' '_')"; done ;;
  excitation)
    printf 'time,soleus_r,tib_ant_l\n0,0.1,0.2\n0.01,0.5,0.05\n0.02,1,0\n' > "$out/two_muscles.csv"
    printf 'time,vasti_r,vasti_l,glut_max_r,glut_max_l\n0,0.3,0.3,0.2,0.2\n1,0.3,0.3,0.2,0.2\n' > "$out/standing.csv"
    printf 'time\n0\n' > "$out/time_only.csv" ;;
  first_step) for i in 1 2 3 4; do head -c 400 /dev/urandom > "$out/random_$i"; done ;;
  *) echo "unknown target $t" >&2; exit 2 ;;
esac
