import atexit
import os
import shutil
import sys
import tempfile
from pathlib import Path

# tests import the independent reference helpers as a plain module
sys.path.insert(0, str(Path(__file__).parent))

ROOT = Path(__file__).resolve().parents[1]

EXAMPLES = ROOT / "examples"

# generated element code goes to a cache of this test run (shared with the
# subprocesses the tests start), never to the user's ~/.cache
if "GEARTRAIN_CACHE_DIR" not in os.environ:
    _cache = tempfile.mkdtemp(prefix="geartrain-test-cache-")
    os.environ["GEARTRAIN_CACHE_DIR"] = _cache
    atexit.register(shutil.rmtree, _cache, True)

# CI runs a fixed set of examples (reproducible results); local runs explore new ones

from hypothesis import settings  # noqa: E402

settings.register_profile("ci", derandomize=True, database=None)
if os.environ.get("CI"):
    settings.load_profile("ci")
