"""``python -m gpsr_smach.demo``: see `gpsr_smach.demo.run`."""

import sys

from gpsr_smach.demo.run import main

sys.exit(main())
