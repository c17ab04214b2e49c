"""pycma driving gaitsim's evaluate_batch: each generation's candidates rolled out in
parallel with the GIL released (docs/python.md).

    python examples/python/cma_evaluate_batch.py [SCENARIO] [GENERATIONS]
"""
import os
import sys

import cma
import numpy as np

import gaitsim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
scenario = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "scenarios", "smoke.yaml")
generations = int(sys.argv[2]) if len(sys.argv) > 2 else 10

sc = gaitsim.load_scenario(scenario)
p = sc.parameters()
x0, std = p["mean"], p["std"]
# search in units of each parameter's declared std, within its declared range
es = cma.CMAEvolutionStrategy(np.zeros(len(x0)), 1.0, {
    "popsize": 16, "seed": 1, "verbose": -9,
    "bounds": [list((p["min"] - x0) / std), list((p["max"] - x0) / std)]})
for g in range(generations):
    Z = np.array(es.ask())
    batch = sc.evaluate_batch(np.clip(x0 + Z * std, p["min"], p["max"]))
    es.tell(list(Z), list(batch.J))
    i = int(np.argmin(batch.J))
    print(f"generation {g + 1}: best J {batch.J[i]:.2f} (walks {batch.duration[i]:.2f} s at {batch.speed[i]:.2f} m/s), "
          f"best so far {es.result.fbest:.2f}")
best = np.clip(x0 + es.result.xbest * std, p["min"], p["max"])
r = sc.evaluate(best, trajectory=False)
print(f"best: J {r.J:.3f}", {k: round(v, 4) for k, v in r.terms.items()})
