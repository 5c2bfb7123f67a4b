"""``python -m geartrain ...``: the same command line as the ``geartrain`` script."""

import sys

from .cli import main

sys.exit(main())
