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
  osim)
    # each OpenSim file cut to two muscles, without display geometry and comments (about
    # 30 KiB instead of 200: mutations of the whole file would be slow and the corpus large)
    for f in $(git ls-files '*.osim'); do
      python3 - "$f" "$out/$(echo "$f" | tr '/' '_')" <<'PY'
import re, sys
t = open(sys.argv[1]).read()
muscle = r'[ \t]*<(Thelen2003Muscle|Millard2012EquilibriumMuscle|Millard2012AccelerationMuscle) name="([^"]+)">.*?</\1>\n'
t = re.sub(muscle, lambda m: m.group(0) if m.group(2) in ("soleus_r", "vasti_l") else "", t, flags=re.S)
t = re.sub(r'[ \t]*<(VisibleObject)[^>/]*>.*?</\1>\n', "", t, flags=re.S)
t = re.sub(r'[ \t]*<!--.*?-->\n?', "", t, flags=re.S)
open(sys.argv[2], "w").write(re.sub(r'\n\s*\n', "\n", t))
PY
    done ;;
  par) copy $(git ls-files 'scenarios/*.par' 'tests/*.par') $(git ls-files 'results/*best.par' | head -20) ;;
  sto) copy $(git ls-files '*.sto') ;;
  scenario_yaml) copy $(git ls-files 'scenarios/*.yaml' | grep -v controller) ;;
  model_yaml) copy $(git ls-files 'models/*.yaml') ;;
  # a three-parameter checkpoint (gaitsim::fuzz::example_checkpoint)
  checkpoint) copy tests/data/fuzz/checkpoint/* ;;
  excitation)
    printf 'time,soleus_r,tib_ant_l\n0,0.1,0.2\n0.01,0.5,0.05\n0.02,1,0\n' > "$out/two_muscles.csv"
    printf 'time,vasti_r,vasti_l,glut_max_r,glut_max_l\n0,0.3,0.3,0.2,0.2\n1,0.3,0.3,0.2,0.2\n' > "$out/standing.csv"
    printf 'time\n0\n' > "$out/time_only.csv" ;;
  first_step) for i in 1 2 3 4; do head -c 400 /dev/urandom > "$out/random_$i"; done ;;
  *) echo "unknown target $t" >&2; exit 2 ;;
esac
