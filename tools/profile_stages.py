#!/usr/bin/env python3
"""Cost per pipeline stage of the closed-loop step, from a perf profile (docs/engine.md).

Thin LTO inlines almost every stage into engine::evaluate, so a plain `perf report` shows
few stages. With DWARF call graphs, perf reports inlined frames too; this script walks each
sample's chain from the innermost frame outward, and the first frame that names a stage
gets the sample (so a libm call counts in the stage that called it). Samples under
Rollout::new count as start-up.

Record and classify (Debian's perf; the release profile keeps debug info):
    perf record -F 999 -g --call-graph dwarf,16384 -o perf.data -- \
        target/release/gaitsim bench --scenario scenarios/ong2019/healthy_self_selected.yaml \
        --par scenarios/ong2019/init/healthy.par --threads 1 --repeats 3
    perf script --inline -F comm,tid,ip,sym -i perf.data > perf.txt
    python3 tools/profile_stages.py perf.txt
Not part of CI.
"""
import sys, re, collections

STAGES = [  # (stage, regex on the frame's symbol), checked per frame, innermost first
    ("muscle paths/moment arms", r"engine::position::(muscle_geometry|path_point|point_active)"),
    ("kinematics", r"engine::position::kinematics"),
    ("muscle: activation+fiber update", r"muscle::(step_activation|min_fiber_length|activation_time_constant)"),
    ("muscle: forces (fiber eq.)", r"engine::actuation::muscle_forces|gaitsim::muscle::"),
    ("contact", r"engine::passive::(contact_forces|sphere_contact)|gaitsim::contact::"),
    ("ligaments", r"engine::passive::(ligament_forces|ligament_torque|quintic_step)"),
    ("mass matrix", r"engine::acceleration::(write_)?mass_matrix"),
    ("solve (Cholesky)", r"engine::acceleration::(solve|cholesky_solve)"),
    ("integrator bookkeeping", r"engine::integrate::"),
    ("objective: metabolics", r"objective::cost_of_transport::|gaitsim::fastmath::"),
    ("objective: head acceleration", r"objective::head_acceleration::|engine::point_acceleration"),
    ("objective: other", r"gaitsim::objective::"),
    ("controller: sensors/ring buffers", r"control::(sample|Channel::read|ControllerState::(samples_back|delayed|lookup|read))"),
    ("controller: state machine", r"control::(update_leg_states|next_states)"),
    ("controller: laws", r"control::(update_from_history|add_terms|update)\b"),
    ("evaluate glue (rhs/zeroing)", r"gaitsim::engine::evaluate$"),
    ("rollout loop (centre of mass, fall check)", r"engine::center_of_mass|rollout::Rollout::step"),
]
STAGES = [(n, re.compile(p)) for n, p in STAGES]
LEAF = collections.Counter(); STAGE = collections.Counter(); LEAF_BY_STAGE = collections.defaultdict(collections.Counter)
total = 0
def frames_of(block):
    out = []
    for line in block[1:]:
        parts = line.strip().split(None, 1)
        if len(parts) == 2:
            out.append(parts[1].replace(" (inlined)", ""))
    return out
def classify(fr):
    if any("Rollout::new" in f or "initial_state" in f for f in fr):
        return "init (Rollout::new)"
    if not any("gaitsim::" in f for f in fr):
        return "outside gaitsim (startup, rayon, kernel)"
    if not any("Rollout::step" in f for f in fr):
        return "scenario load / other gaitsim"
    for f in fr:
        for n, rx in STAGES:
            if rx.search(f):
                return n
    return "unattributed"
blocks, cur = [], []
for line in open(sys.argv[1]):
    if line.strip() == "":
        if cur: blocks.append(cur); cur = []
    else:
        cur.append(line.rstrip("\n"))
if cur: blocks.append(cur)
for b in blocks:
    fr = frames_of(b)
    if not fr: continue
    total += 1
    s = classify(fr)
    STAGE[s] += 1
    # leaf = innermost non-inlined symbol is not visible here; use innermost frame name
    leaf = fr[0]
    LEAF_BY_STAGE[s][leaf] += 1
print(f"samples: {total}")
for s, c in STAGE.most_common():
    top = ", ".join(f"{k.split('::')[-1] if 'gaitsim' in k or 'nalgebra' in k else k} {100*v/c:.0f}%" for k, v in LEAF_BY_STAGE[s].most_common(5))
    print(f"{100*c/total:6.2f}%  {c:5d}  {s:45s} | innermost frames: {top}")

# libm share per stage (innermost frame in libm / compiler-builtins floor)
LIBM = re.compile(r"__sincos|sincos|do_sin|do_cos|__ieee754_exp|__GI___exp|exp_inline|__exp1|__ieee754_pow|__pow|log_inline|pow@@|exp@@|__expm1|expm1|floor|libc_fe|fenv|math_config|checkint|specialcase|top12|reduce_sincos|__branred|e_exp|e_pow")
print("\nlibm (sin/cos/exp/pow/expm1/floor) samples by calling stage:")
lib_total = 0
for s in STAGE:
    n = sum(v for k, v in LEAF_BY_STAGE[s].items() if LIBM.search(k))
    lib_total += n
    if n: print(f"  {s:45s} {100*n/total:5.2f}% of all samples ({100*n/STAGE[s]:.0f}% of the stage)")
print(f"  total libm {100*lib_total/total:.2f}%")
