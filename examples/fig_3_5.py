"""
Thesis Fig. 3.5
================

Regenerate thesis Fig. 3.5 (Models A, B, C, 10-20,000 Hz) as fig_3_5.png.

Run: python examples/fig_3_5.py [OUT_DIR]
"""

import sys
from pathlib import Path

from geartrain.thesis.figures import fig_3_5

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
ax = fig_3_5(None)
ax.figure.savefig(out / "fig_3_5.png", dpi=120)
print(f"wrote {out / 'fig_3_5.png'}")
