"""Project-wide test settings: ROS 2 stays on loopback, in a domain of its own.

scripts/test sets both already; this covers a bare ``pytest`` run too, so no
test can ever send DDS traffic beyond this machine. The report header names the
smach backend the run's machines (and the nodes it starts) run on.
"""

import os

from gpsr_smach.node.ros_env import use_local_ros_env

use_local_ros_env()
os.environ.setdefault("ROS_DOMAIN_ID", str(10 + os.getpid() % 90))


def pytest_report_header() -> str:
    import smach_compat  # GPSR_SMACH_BACKEND: builtin (default) or upstream

    return f"smach backend: {smach_compat.describe_backend()}"
