"""Project-wide test settings: ROS 2 stays on loopback, in a domain of its own.

scripts/test sets both already; this covers a bare ``pytest`` run too, so no
test can ever send DDS traffic beyond this machine. A pytest-xdist worker
(scripts/test runs two) claims a ROS domain of its own with the project's lock
files, so the nodes one worker's tests start never meet the other's. The
report header names the smach backend the run's machines (and the nodes it
starts) run on.
"""

import os

from gpsr_smach.evaluation.config import DEFAULT_DOMAINS
from gpsr_smach.evaluation.domains import DomainLease, claim_domain
from gpsr_smach.node.ros_env import use_local_ros_env

use_local_ros_env()

_worker_domain: DomainLease | None = None
if os.environ.get("PYTEST_XDIST_WORKER"):
    # before any test (or rclpy.init) reads it; held until the worker exits
    _worker_domain = claim_domain(*DEFAULT_DOMAINS)
    os.environ["ROS_DOMAIN_ID"] = str(_worker_domain.domain_id)
os.environ.setdefault("ROS_DOMAIN_ID", str(10 + os.getpid() % 90))


def pytest_report_header() -> str:
    import smach_compat  # GPSR_SMACH_BACKEND: builtin (default) or upstream

    return f"smach backend: {smach_compat.describe_backend()}"
