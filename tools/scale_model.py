#!/usr/bin/env python3
"""Scale the published Ong et al. 2019 model with OpenSim 4.6's ScaleTool.

Writes a marker-free ScaleTool setup (ModelScaler with manual scale factors only, the same
factor on every body and axis; no MarkerPlacer: with one whose apply is false,
ScaleTool::run reports failure after writing the model, opensim-core 4.6
OpenSim/Tools/MarkerPlacer.cpp line 237) and runs it, as OpenSim's GUI would for a
subject measured by hand. The subject mass keeps the generic model's body-mass index
(mass x factor^2) and preserve_mass_distribution keeps each body's share of it. The
ScaleTool scales bodies (mass centres, inertias), joint frames, path points, the coupled
knee's translation splines (it wraps them in MultiplierFunction) and the muscles' optimal
fiber and tendon slack lengths.

Needs OpenSim's Python package (python3 -m venv venv && venv/bin/pip install opensim).
Not part of CI: the scaled models it wrote are committed in tests/data/opensim_models/.

Usage: venv/bin/python tools/scale_model.py MODEL.osim FACTOR NAME OUTDIR
e.g.   venv/bin/python tools/scale_model.py \\
           scenarios/ong2019/published/import/models/gait9dof18musc_Thelen_20170320.osim \\
           0.9 gait9dof18musc_scaled_0.9 tests/data/opensim_models
"""
import os
import sys

import opensim as osim

SETUP = """<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ScaleTool name="{name}">
    <mass>{mass!r}</mass>
    <height>-1</height>
    <age>-1</age>
    <GenericModelMaker>
      <model_file>{model}</model_file>
    </GenericModelMaker>
    <ModelScaler>
      <apply>true</apply>
      <scaling_order> manualScale</scaling_order>
      <ScaleSet>
        <objects>
{scales}
        </objects>
      </ScaleSet>
      <preserve_mass_distribution>true</preserve_mass_distribution>
      <output_model_file>{out}</output_model_file>
    </ModelScaler>
  </ScaleTool>
</OpenSimDocument>
"""

SCALE = """          <Scale>
            <scales> {f!r} {f!r} {f!r}</scales>
            <segment>{body}</segment>
            <apply>true</apply>
          </Scale>"""


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    model_path, factor, name, outdir = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4]
    print(osim.GetVersionAndDate())
    model = osim.Model(model_path)
    state = model.initSystem()
    bodies = [model.getBodySet().get(i).getName() for i in range(model.getBodySet().getSize())]
    mass = model.getTotalMass(state) * factor ** 2
    os.makedirs(outdir, exist_ok=True)
    out = os.path.abspath(os.path.join(outdir, name + ".osim"))
    setup = os.path.join(outdir, name + "_setup.xml")
    with open(setup, "w") as f:
        f.write(SETUP.format(name=name, mass=mass, model=os.path.abspath(model_path), out=out,
                             scales="\n".join(SCALE.format(f=factor, body=b) for b in bodies)))
    if not osim.ScaleTool(setup).run():
        sys.exit("ScaleTool failed")
    os.remove(setup)  # it holds absolute paths of this machine; the README gives the command
    scaled = osim.Model(out)
    print(f"wrote {out}: {len(bodies)} bodies x {factor}, total mass {scaled.getTotalMass(scaled.initSystem())} kg")


if __name__ == "__main__":
    main()
