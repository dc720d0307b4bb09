"""ROS domain ids claimed with lock files, so parallel workers and runs never share one.

The lock files are scripts/_ros_env.sh's (``/tmp/gpsr-ros-domain-<id>.lock``,
flock), so evaluation workers, tests and demos started by the scripts avoid
each other. A lease holds its lock until released or the process ends.
"""

from __future__ import annotations

import fcntl
import os
import random
from dataclasses import dataclass
from pathlib import Path
from typing import IO

LOCK_DIR = Path("/tmp")


class NoFreeDomain(RuntimeError):
    """Every domain id of the range is claimed."""


@dataclass
class DomainLease:
    """A claimed ROS domain id; ``release()`` frees it."""

    domain_id: int
    _file: IO[str] | None

    def release(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None


def _try_lock(domain_id: int) -> DomainLease | None:
    fh = open(LOCK_DIR / f"gpsr-ros-domain-{domain_id}.lock", "w")
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fh.close()
        return None
    return DomainLease(domain_id, fh)


def claim_domain(lo: int, hi: int, prefer: int | None = None,
                 rng: random.Random | None = None) -> DomainLease:
    """A free domain id in lo..hi (``prefer`` first when it is free), in random order."""
    ids = list(range(lo, hi + 1))
    (rng or random.Random(os.getpid())).shuffle(ids)
    if prefer is not None:
        ids = [prefer] + [i for i in ids if i != prefer]
    for domain_id in ids:
        lease = _try_lock(domain_id)
        if lease is not None:
            return lease
    raise NoFreeDomain(f"no free ROS domain id in {lo}..{hi}")


def preferred_domain() -> int | None:
    """An already-set ``ROS_DOMAIN_ID`` (honoured for the first worker), or None."""
    text = os.environ.get("ROS_DOMAIN_ID", "")
    return int(text) if text.isdigit() else None
