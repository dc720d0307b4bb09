"""``python -m gpsr_smach.evaluation``: the same as ``scripts/evaluate`` after set-up."""

import sys

from .cli import main

sys.exit(main())
