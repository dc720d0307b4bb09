"""``python -m interpretation``: see ``interpretation.cli``."""

import sys

from .cli import main

sys.exit(main())
