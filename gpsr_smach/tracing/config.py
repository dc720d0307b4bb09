"""How a run is traced: on or off, where the file goes, which viewer to stream to."""

from __future__ import annotations

import os
import time
import uuid
from dataclasses import dataclass, field

#: Where traces go when no path is given (relative to the working directory).
DEFAULT_TRACE_DIR = "traces"


def new_run_id() -> str:
    """A run id that sorts by start time and is unique enough for one machine."""
    return time.strftime("%Y%m%d-%H%M%S") + "-" + uuid.uuid4().hex[:6]


@dataclass(frozen=True)
class TraceConfig:
    """Settings of one trace (the executor maps its ROS parameters onto these).

    - enabled: tracing is on unless switched off (parameter ``trace:=false``).
    - path: the ``.rrd`` file; None means ``traces/<run_id>.rrd``.
    - viewer_url: a running rerun viewer to stream to as well, e.g.
      ``rerun+http://127.0.0.1:9876/proxy``; None streams nowhere.
    - image_max_width: camera frames are shrunk (by an integer stride) to at most this width.
    - flush_interval / flush_events: buffered events are sent to rerun when this much wall
      time has passed or this many are waiting, so most calls only append to a list.
    - path_min_step: the robot's path gets a new point when it moved this far (m).
    - path_interval: the path line is re-logged at most once per this much sim time (s).
    - viewer_probe_interval: how often (wall s) to check that the viewer is still there.
    """

    enabled: bool = True
    path: str | None = None
    viewer_url: str | None = None
    run_id: str = field(default_factory=new_run_id)
    application_id: str = "gpsr_smach"
    image_max_width: int = 160
    flush_interval: float = 0.25
    flush_events: int = 512
    path_min_step: float = 0.05
    path_interval: float = 1.0
    viewer_probe_interval: float = 2.0

    def resolved_path(self) -> str:
        """The file this trace is written to."""
        return self.path or os.path.join(DEFAULT_TRACE_DIR, f"{self.run_id}.rrd")
