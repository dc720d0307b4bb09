"""Execution traces of the GPSR executor, as rerun recordings, and reading them back.

The executor holds a `Recorder` (`open_recorder(TraceConfig(...))`): a
`TraceRecorder` writing one ``.rrd`` per run (and streaming to a viewer when
given one), or a `NullRecorder` when tracing is off. `read_trace` reads a
recording back; `scripts/replay` shows it. Entity paths: `ENTITY_PATHS.md`.
"""

from gpsr_smach.tracing.config import TraceConfig
from gpsr_smach.tracing.protocol import NullRecorder, Recorder
from gpsr_smach.tracing.recorder import TraceRecorder, open_recorder

__all__ = ["NullRecorder", "Recorder", "TraceConfig", "TraceRecorder", "open_recorder"]
