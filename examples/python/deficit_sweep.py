"""A plantarflexor weakness sweep in a loop, collected with pandas: the healthy parameters
evaluated on scenarios with a weaker soleus and gastrocnemius (no re-optimization; for
the paper's protocol, optimize each case: docs/optimization.md).

    python examples/python/deficit_sweep.py
"""
import os

import pandas as pd

import gaitsim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
healthy = gaitsim.load_scenario(os.path.join(ROOT, "scenarios", "ong2019", "healthy_self_selected.yaml"))
healthy.set("simulation.duration", 5.0)
par = os.path.join(ROOT, "scenarios", "ong2019", "init", "healthy.par")

rows = []
for weakness in [0.0, 0.2, 0.4, 0.6, 0.8]:
    sc = healthy if weakness == 0 else healthy.with_deficit("soleus", weakness).with_deficit("gastroc", weakness)
    r = sc.evaluate(sc.values_from_par(par), trajectory=True)
    traj = r.trajectory_frame()
    rows.append({"weakness": weakness, "J": r.J, "fell": r.fell, "walked_s": r.duration, "speed_m_s": r.speed,
                 "cost_of_transport": r.terms["cost_of_transport"], "steps": r.steps,
                 "peak_ankle_angle_r": traj["ankle_angle_r"].max()})
table = pd.DataFrame(rows)
print(table.to_string(index=False))
