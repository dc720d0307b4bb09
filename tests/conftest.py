"""Project-wide test settings: ROS 2 stays on loopback, in a domain of its own.

scripts/test sets both already; this covers a bare ``pytest`` run too, so no
test can ever send DDS traffic beyond this machine.
"""

import os

from gpsr_smach.ros_env import use_local_ros_env

use_local_ros_env()
os.environ.setdefault("ROS_DOMAIN_ID", str(10 + os.getpid() % 90))
