import sys
from pathlib import Path

# tests import the independent reference helpers as a plain module
sys.path.insert(0, str(Path(__file__).parent))

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
