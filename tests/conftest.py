import sys
from pathlib import Path

# tests import the independent reference helpers as a plain module
sys.path.insert(0, str(Path(__file__).parent))

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"

# CI runs a fixed set of examples (reproducible results); local runs explore new ones
import os  # noqa: E402

from hypothesis import settings  # noqa: E402

settings.register_profile("ci", derandomize=True, database=None)
if os.environ.get("CI"):
    settings.load_profile("ci")
