"""The ROS 2 environment the project's own processes run in: DDS on this machine only.

Every harness that starts nodes (the demo, the evaluation, the benchmarks, the tests)
takes its environment from :func:`local_ros_env`, and ``scripts/_ros_env.sh`` sets the
same variables for the shell scripts, so a node started by any of them

* discovers peers on loopback only (``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``), and
* binds its DDS sockets to loopback only (the Fast DDS profile ``LOOPBACK_PROFILE``,
  through ``FASTRTPS_DEFAULT_PROFILES_FILE``).

Each is a default: a variable already set wins (a robot network sets its own range and
profile; an empty ``FASTRTPS_DEFAULT_PROFILES_FILE`` means Fast DDS's defaults).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, MutableMapping
from pathlib import Path

__all__ = ["LOOPBACK_PROFILE", "local_ros_env", "use_local_ros_env"]

#: Fast DDS participant profile: UDP on 127.0.0.1 and shared memory, no multicast.
# gpsr_smach/data, where scripts/_ros_env.sh finds it too
LOOPBACK_PROFILE = Path(__file__).resolve().parents[1] / "data" / "fastdds_loopback.xml"

_DEFAULTS = {
    "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
    "FASTRTPS_DEFAULT_PROFILES_FILE": str(LOOPBACK_PROFILE),
    # pybullet's EGL renderer goes through Mesa, which would write a cache under $HOME
    "MESA_SHADER_CACHE_DISABLE": "true",
}


def local_ros_env(base: Mapping[str, str] | None = None, domain_id: int | None = None) -> dict[str, str]:
    """A copy of ``base`` (default: this process's environment) with the local defaults
    filled in, and ``ROS_DOMAIN_ID`` set when ``domain_id`` is given."""
    env = dict(os.environ if base is None else base)
    use_local_ros_env(env)
    if domain_id is not None:
        env["ROS_DOMAIN_ID"] = str(domain_id)
    return env


def use_local_ros_env(env: MutableMapping[str, str] | None = None) -> None:
    """Fill the local defaults into ``env`` in place (default: this process's environment,
    which must happen before rclpy is initialised to take effect)."""
    target = os.environ if env is None else env
    for name, value in _DEFAULTS.items():
        target.setdefault(name, value)
