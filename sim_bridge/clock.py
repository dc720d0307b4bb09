"""Simulated time and the one thread that advances it.

Thread safety: every access to pybullet and to the world's state happens under `lock` (a
re-entrant lock; `cond` is a condition on it). The sim thread takes the lock for a small batch
of physics steps, then notifies `cond`; skill threads set up motions under the lock and wait on
`cond` until their motion ends, their goal is cancelled or their sim-time budget runs out.

Time: while some skill waits on sim time (`hurry`), physics steps as fast as the machine allows
(or at `real_time_factor` when that is > 0); while nobody waits, the clock runs at
`idle_factor` times real time, so timeouts of a client still pass.

The clock knows nothing of what a step does: its owner passes `advance`, called under the
lock after every tick of `dt`, so the pacing and the waits can be reasoned about on their own.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from sim_bridge.skill_io import SkillContext


class SimClock:
    """Sim time `now`, stepped by `dt` either by the sim thread (`start`) or, without one, by
    whoever waits (`step`, `wait_until`)."""

    def __init__(self, dt: float, advance: Callable[[], None], real_time_factor: float = 0.0,
                 idle_factor: float = 1.0):
        self.dt = dt
        self.real_time_factor = real_time_factor
        self.idle_factor = idle_factor
        self.lock = threading.RLock()
        self.cond = threading.Condition(self.lock)
        self.now = 0.0
        #: Set for good by `close`: every wait returns at once.
        self.closed = False
        self._advance = advance
        self._hurry = 0
        self._running = False
        self._thread: threading.Thread | None = None

    def tick(self) -> None:
        """One physics step: time moves on by dt, then the world follows (under the lock)."""
        self.now += self.dt
        self._advance()

    # ------------------------------------------------------------------ thread
    def start(self) -> None:
        if self._thread is not None:
            return
        self._running = True
        self._thread = threading.Thread(target=self._loop, name="sim", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._running = False
        if self._thread is not None:
            self._thread.join(timeout=5.0)
            self._thread = None
        with self.cond:
            self.cond.notify_all()

    def close(self) -> None:
        """Stop for good: waiting skills return at once."""
        self.closed = True
        self.stop()

    def _loop(self) -> None:
        wall0, sim0, mode = time.monotonic(), self.now, None
        while self._running:
            hurry = self._hurry > 0
            factor = self.real_time_factor if self.real_time_factor > 0 else (0.0 if hurry else self.idle_factor)
            if factor != mode:
                wall0, sim0, mode = time.monotonic(), self.now, factor
            if factor <= 0:
                with self.cond:
                    for _ in range(8):
                        self.tick()
                    self.cond.notify_all()
                time.sleep(0)  # let other threads take the GIL
                continue
            target = sim0 + (time.monotonic() - wall0) * factor
            with self.cond:
                n = 0
                while self.now + self.dt <= target and n < 64:
                    self.tick()
                    n += 1
                if n:
                    self.cond.notify_all()
            if n < 64:
                time.sleep(0.002)

    # ------------------------------------------------------------------ waiting
    @contextmanager
    def hurry(self) -> Iterator[None]:
        """While inside, the clock runs as fast as it can (someone waits on sim time)."""
        with self.lock:
            self._hurry += 1
        try:
            yield
        finally:
            with self.lock:
                self._hurry -= 1

    def step(self, seconds: float) -> None:
        """Advance sim time by `seconds` in the calling thread (tests without the sim thread)."""
        with self.cond:
            for _ in range(max(1, int(round(seconds / self.dt)))):
                self.tick()
            self.cond.notify_all()

    def wait_until(self, predicate: Callable[[], bool], timeout: float, ctx: SkillContext) -> str:
        """Wait (holding no lock meanwhile) until predicate() holds: "ok"; or the sim-time
        budget runs out: "timeout"; or the goal is cancelled: "cancelled"; or the wall cap:
        "wall_timeout". The predicate runs under the lock."""
        wall_end = time.monotonic() + ctx.wall_cap
        with self.hurry(), self.cond:
            end = self.now + timeout
            while True:
                if predicate():
                    return "ok"
                if ctx.cancelled():
                    return "cancelled"
                if self.now >= end:
                    return "timeout"
                if time.monotonic() > wall_end or self.closed:
                    return "wall_timeout"
                if self._thread is None:  # no sim thread (tests): step here
                    for _ in range(8):
                        self.tick()
                    continue
                self.cond.wait(0.02)

    def sleep(self, seconds: float, ctx: SkillContext) -> str:
        return self.wait_until(lambda: False, seconds, ctx) if seconds > 0 else "ok"
