"""Runs the commands of an evaluation on parallel workers, with a progress bar.

Commands are split among workers round robin (command i goes to worker
i mod W), and each worker runs its share in order, so the same seed and the
same number of workers give the same per-worker sequence of skill attempts
(the simulator's fault draws depend on how many attempts came before). Each
recovery mode starts fresh workers, so "on" and "off" see the same draws.
"""

from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable
from typing import Protocol

from tqdm import tqdm

from world_model.reasons import Reason

from .jobs import CommandJob
from .records import CommandRecord, broken_record
from .result import ModeResult


class Worker(Protocol):
    """Runs one command at a time; never raises for a command that went wrong."""

    def run(self, job: CommandJob) -> CommandRecord: ...

    def close(self) -> None: ...


#: (worker index, recovery on?, stop event) -> a started worker. May raise if it cannot start.
#: The worker should give up its current command soon after the stop event is set.
WorkerFactory = Callable[[int, bool, threading.Event], Worker]


def _partition(jobs: list[CommandJob], workers: int) -> list[list[CommandJob]]:
    return [jobs[w::workers] for w in range(workers)]


def _worker_loop(index: int, recovery: bool, jobs: list[CommandJob], factory: WorkerFactory,
                 out: queue.Queue[CommandRecord], stop: threading.Event) -> None:
    try:
        worker = factory(index, recovery, stop)
    except Exception as exc:  # a worker that cannot start fails its commands, not the run
        for job in jobs:
            out.put(broken_record(job.index, recovery, job.text, job.tasks, Reason.INTERNAL,
                                  f"worker {index} could not start: {exc}", worker=index))
        return
    try:
        for job in jobs:
            if stop.is_set():
                break
            try:
                record = worker.run(job)
            except Exception as exc:
                record = broken_record(job.index, recovery, job.text, job.tasks, Reason.INTERNAL,
                                       f"worker {index}: {type(exc).__name__}: {exc}",
                                       worker=index)
            out.put(record)
    finally:
        worker.close()


def run_mode(jobs: list[CommandJob], recovery: bool, workers: int, factory: WorkerFactory,
             progress: bool = True) -> ModeResult:
    """Run every job once with the given recovery setting; the records and the wall time."""
    started = time.monotonic()
    out: queue.Queue[CommandRecord] = queue.Queue()
    stop = threading.Event()
    shares = [s for s in _partition(jobs, workers) if s]
    threads = [
        threading.Thread(target=_worker_loop, args=(w, recovery, share, factory, out, stop),
                         name=f"eval-worker-{w}", daemon=True)
        for w, share in enumerate(shares)
    ]
    for t in threads:
        t.start()
    records: list[CommandRecord] = []
    bar = tqdm(total=len(jobs), desc=f"recovery {'on' if recovery else 'off'}", unit="cmd",
               disable=None if progress else True, dynamic_ncols=True, mininterval=0.5)
    try:
        while len(records) < len(jobs):
            try:
                record = out.get(timeout=0.5)
            except queue.Empty:
                if not any(t.is_alive() for t in threads) and out.empty():
                    break
                continue
            records.append(record)
            ok = sum(1 for r in records if r.succeeded)
            bar.set_postfix_str(f"succeeded {ok}/{len(records)}")
            bar.update(1)
    except KeyboardInterrupt:
        stop.set()
        raise
    finally:
        bar.close()
        stop.set()
        for t in threads:
            t.join()
    return ModeResult(recovery=recovery, records=records, wall_s=time.monotonic() - started)
