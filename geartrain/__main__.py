"""``python -m geartrain ...``: the same command line as the ``geartrain`` script."""

import sys

from geartrain.cli import main

sys.exit(main())
