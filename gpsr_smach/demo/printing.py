"""How the demo shows the dialogue: speech lines with sim time, plans, task outcomes, the
closing summary (rich), and the `Printer` that puts lines from three topics in sim-time order.
"""

from __future__ import annotations

import heapq
import queue
import threading
import time
from typing import Any

from rich.console import Console, Group
from rich.padding import Padding
from rich.rule import Rule
from rich.table import Table
from rich.text import Text

from world_model.reasons import Reason

SPEAKER_STYLE = {"robot": "bold cyan", "operator": "bold yellow"}


def speech_line(stamp: float, speaker: str, text: str) -> Table:
    """One line of the dialogue: sim time, who, what (long sentences wrap under the text)."""
    line = Table.grid(padding=(0, 1))
    line.add_column(no_wrap=True)
    line.add_column(no_wrap=True, justify="right", min_width=9)
    line.add_column(ratio=1)
    line.add_row(Text(f"[{stamp:7.1f}s]", style="dim"),
                 Text(f"{speaker}:", style=SPEAKER_STYLE.get(speaker, "bold magenta")), text)
    return line


def plan_table(text: str, tasks: list[dict[str, Any]]) -> Group:
    """The task list of an understood command."""
    table = Table(show_edge=False, header_style="bold", padding=(0, 1))
    table.add_column("step", justify="right")
    table.add_column("action_type", style="green")
    table.add_column("params")
    for t in tasks:
        table.add_row(str(t.get("step")), str(t.get("action_type")), " ".join(map(str, t.get("params", []))))
    return Group(Padding(Text.assemble(("plan", "bold green"), f" for “{text}”"), (0, 0, 0, 11)),
                 Padding(table, (0, 0, 0, 11)))


OUTCOME_STYLE = {"succeeded": "green", "failed": "red", "skipped": "yellow", "cancelled": "yellow",
                 "not_understood": "red"}


def outcome_table(summary: dict[str, Any]) -> Group:
    """How each task of a command went."""
    overall = str(summary.get("outcome", "?"))
    title = Text.assemble(("outcome", "bold"), ": ", (overall, OUTCOME_STYLE.get(overall, "bold")))
    table = Table(show_edge=False, header_style="bold", padding=(0, 1))
    table.add_column("step", justify="right")
    table.add_column("action_type")
    table.add_column("outcome")
    table.add_column("reason / message")
    for o in summary.get("outcomes", []):
        oc = str(o.get("outcome"))
        reason, message = str(o.get("reason") or ""), str(o.get("message") or "")
        why = " — ".join(x for x in (reason if reason != Reason.OK else "", message if message != "done" else "") if x)
        table.add_row(str(o.get("step")), str(o.get("action_type")), Text(oc, OUTCOME_STYLE.get(oc, "")), why)
    return Group(Padding(title, (0, 0, 0, 11)), Padding(table, (0, 0, 0, 11)))


def summary_table(commands: list[dict[str, Any]]) -> Table:
    """The demo summary: each command and how it went."""
    table = Table(title=Text("the session", style="bold"), title_justify="left", show_edge=False,
                  header_style="bold", padding=(0, 1))
    table.add_column("#", justify="right")
    table.add_column("command")
    table.add_column("outcome")
    table.add_column("tasks")
    for i, c in enumerate(commands, 1):
        oc = str(c.get("outcome", "?"))
        tasks = c.get("outcomes", [])
        done = sum(1 for o in tasks if o.get("outcome") == "succeeded")
        table.add_row(str(i), str(c.get("text", "")), Text(oc, OUTCOME_STYLE.get(oc, "")),
                      f"{done}/{len(tasks)}" if tasks else "-")
    return table



class Printer:
    """Prints the dialogue in sim-time order. Speech (two topics) and session events (a third)
    arrive in no fixed order between topics, so each line waits `HOLD` wall seconds in a buffer
    and lines leave it by sim time stamp (ties: a step's title first, then arrival order) from
    one printing thread. Each step's title goes just before the robot's "I am ready" that asks
    for it."""

    HOLD = 0.5  # wall seconds a line waits for earlier ones from another topic

    def __init__(self, console: Console) -> None:
        self.console = console
        self.titles: queue.Queue[str] = queue.Queue()
        self._lock = threading.Condition()
        self._heap: list[tuple[float, int, int, float, Any]] = []
        self._seq = 0
        self._last = 0.0
        self._closed = False
        self._thread = threading.Thread(target=self._print_loop, name="demo_printer", daemon=True)
        self._thread.start()

    def add(self, renderable: Any, stamp: float | None = None, first: bool = False) -> None:
        """Queue a line at sim time ``stamp`` (None: the latest stamp seen, i.e. now)."""
        with self._lock:
            if stamp is None or stamp <= 0.0:
                stamp = self._last
            self._last = max(self._last, stamp)
            self._seq += 1
            heapq.heappush(self._heap, (stamp, 0 if first else 1, self._seq, time.monotonic(), renderable))
            self._lock.notify()

    def ready(self, stamp: float) -> None:
        """The robot says it is ready: the next step's title goes first."""
        try:
            title = self.titles.get_nowait()
        except queue.Empty:
            return
        if title:
            self.add(Rule(Text(title, style="bold"), align="left"), stamp, first=True)

    def _print_loop(self) -> None:
        with self._lock:
            while True:
                if not self._heap:
                    if self._closed:
                        return
                    self._lock.wait(0.5)
                    continue
                due = self._heap[0][3] + self.HOLD - time.monotonic()
                if due > 0 and not self._closed:
                    self._lock.wait(due)
                    continue
                item = heapq.heappop(self._heap)
                try:
                    self.console.print(item[4])
                except Exception:  # noqa: BLE001 - printing must never stop the demo
                    pass

    def close(self) -> None:
        """Print what is left (in order) and stop the printing thread."""
        with self._lock:
            self._closed = True
            self._lock.notify()
        self._thread.join(5.0)

