"""
Thesis Figs. 3.7-3.14: the sensitivity studies
==============================================

Tables 3.3-3.6 of the thesis as studies on Models B and C: the bearing force at the
input pinion for each case (STE, friction, damping; LOA and OLOA; friction per mesh;
bearing stiffness), written as fig_3_7.png ... fig_3_14.png.

Run: python examples/fig_3_7_to_3_14.py [OUT_DIR]
"""

import sys
from pathlib import Path

from geartrain.thesis import studies as ts

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
for study, spec in ts.STUDIES.items():
    for model, name in spec["figures"].items():
        fig = ts.figure(study, model)
        fig.savefig(out / f"{name}.png", dpi=110)
        print(f"wrote {out / name}.png")
