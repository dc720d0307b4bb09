"""Property-based tests: random nested StateMachines, Concurrences and Iterators.

Every generated machine uses the outcomes ``a``, ``b`` and ``preempted``;
transitions only go forward, so every run terminates. Checked for every run:
it ends in a declared outcome, each container's callbacks fire in order with
consistent active states, userdata flows only through declared keys, and a
preempt at any point ends the run with ``preempted`` and runs nothing more.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import smach_compat as smach

from .conftest import builtin_only, current_loggers

# The generated trees hold Concurrences, which standalone-smach cannot run, and the checks
# are the core's (its preemption, its 'None' active states).
pytestmark = builtin_only("random trees hold Concurrences (standalone-smach cannot run them) "
                          "and are checked against the core's semantics")

OUTCOMES = ["a", "b", "preempted"]
KEYS = ["k0", "k1", "k2"]
PROPERTY_SETTINGS = settings(max_examples=60, deadline=None,
                             suppress_health_check=[HealthCheck.too_slow])


# -- machine specifications -----------------------------------------------------------
@dataclass
class LeafSpec:
    outcome: str
    inputs: list[str]
    outputs: list[str]


@dataclass
class MachineSpec:
    children: list[Any]
    targets: list[dict[str, str]]  # per child: 'a'/'b' -> later child label or outcome
    inputs: list[str]
    outputs: list[str]


@dataclass
class ConcurrenceSpec:
    children: list[Any]
    outcome_map: dict[str, dict[str, str]]
    inputs: list[str]
    outputs: list[str]


@dataclass
class IteratorSpec:
    child: Any
    items: int
    inputs: list[str]
    outputs: list[str]


key_sets = st.lists(st.sampled_from(KEYS), unique=True, max_size=2)
leaves = st.builds(LeafSpec, st.sampled_from(["a", "b"]), key_sets, key_sets)


@st.composite
def machines(draw: Any, sub: Any) -> MachineSpec:
    children = draw(st.lists(sub, min_size=1, max_size=3))
    targets = []
    for i in range(len(children)):
        choices = [f"C{j}" for j in range(i + 1, len(children))] + ["a", "b"]
        targets.append({o: draw(st.sampled_from(choices)) for o in ("a", "b")})
    return MachineSpec(children, targets, draw(key_sets), draw(key_sets))


@st.composite
def concurrences(draw: Any, sub: Any) -> ConcurrenceSpec:
    children = draw(st.lists(sub, min_size=1, max_size=3))
    labels = [f"C{i}" for i in range(len(children))]
    conditions = draw(st.dictionaries(st.sampled_from(labels), st.sampled_from(["a", "b"]),
                                      max_size=len(labels)))
    return ConcurrenceSpec(children, {"b": conditions} if conditions else {},
                           draw(key_sets), draw(key_sets))


@st.composite
def iterators(draw: Any, sub: Any) -> IteratorSpec:
    return IteratorSpec(draw(sub), draw(st.integers(0, 3)), draw(key_sets), draw(key_sets))


def trees(depth: int) -> Any:
    if depth == 0:
        return leaves
    sub = trees(depth - 1)
    return st.one_of(leaves, machines(sub), concurrences(sub), iterators(sub))


root_specs = machines(trees(2))


# -- building and observing --------------------------------------------------------------
@dataclass
class Run:
    """Everything observed during one run."""

    violations: list[str] = field(default_factory=list)
    logs: dict[int, list[tuple[Any, ...]]] = field(default_factory=dict)
    writers: dict[str, tuple[str, ...]] = field(default_factory=dict)  # leaf id -> ancestors' outputs
    visits: dict[str, int] = field(default_factory=dict)
    log_lock: threading.Lock = field(default_factory=threading.Lock)
    # Held while a leaf checks its flag and works, and while the trigger preempts:
    # work is then either before the preempt or sees it.
    work_lock: threading.Lock = field(default_factory=threading.Lock)
    preempt_issued: bool = False
    trigger: tuple[str, int, bool] | None = None  # (leaf id, visit, services it)
    root: Any = None
    states: list[Any] = field(default_factory=list)

    def note(self, container: Any, *event: Any) -> None:
        with self.log_lock:
            self.logs.setdefault(id(container), []).append(event)


class PropLeaf(smach.State):
    def __init__(self, spec: LeafSpec, leaf_id: str, parent: Any, label: str, run: Run,
                 outputs_along_path: list[set[str]]) -> None:
        smach.State.__init__(self, outcomes=OUTCOMES, input_keys=spec.inputs,
                             output_keys=spec.outputs)
        self.spec, self.leaf_id, self.parent, self.label, self.run = spec, leaf_id, parent, label, run
        self.path_outputs = outputs_along_path

    def execute(self, ud: Any) -> str:
        run = self.run
        run.note(self.parent, "run", self.label)
        active = self.parent.get_active_states()
        if self.label not in active:
            run.violations.append(f"{self.leaf_id} runs but parent's active states are {active}")
        with run.work_lock:
            if self.preempt_requested():
                self.service_preempt()
                return "preempted"
            if run.preempt_issued:
                run.violations.append(f"{self.leaf_id} ran after the preempt")
            run.visits[self.leaf_id] = visit = run.visits.get(self.leaf_id, 0) + 1
            for key in KEYS:
                if key in self.spec.inputs:
                    if key in ud:
                        _ = getattr(ud, key)
                    continue
                try:
                    getattr(ud, key)
                    run.violations.append(f"{self.leaf_id} read undeclared {key}")
                except smach.InvalidUserCodeError:
                    pass
            for key in KEYS:
                try:
                    setattr(ud, key, self.leaf_id)
                    if key not in self.spec.outputs:
                        run.violations.append(f"{self.leaf_id} wrote undeclared {key}")
                except smach.InvalidUserCodeError:
                    if key in self.spec.outputs:
                        run.violations.append(f"{self.leaf_id} could not write {key}")
            if run.trigger and run.trigger[:2] == (self.leaf_id, visit):
                run.preempt_issued = True
                run.root.request_preempt()
                if run.trigger[2]:
                    self.service_preempt()
                    return "preempted"
        return self.spec.outcome


def observe(container: Any, kind: str, label: str | None, parent: Any, run: Run) -> None:
    def on_start(ud: Any, initial: list[str]) -> None:
        if parent is not None:
            run.note(parent, "run", label)
        run.note(container, "start", list(initial))

    def on_transition(ud: Any, active: list[str]) -> None:
        run.note(container, "trans", list(active))

    def on_end(ud: Any, terminal: list[str], outcome: str) -> None:
        if outcome not in container.get_registered_outcomes():
            run.violations.append(f"{kind} {label} ended with undeclared outcome {outcome!r}")
        run.note(container, "end", list(terminal), outcome)

    container.register_start_cb(on_start)
    container.register_transition_cb(on_transition)
    container.register_termination_cb(on_end)


def build(spec: Any, run: Run, label: str | None, parent: Any,
          path_outputs: list[set[str]], counter: list[int]) -> Any:
    if isinstance(spec, LeafSpec):
        counter[0] += 1
        leaf = PropLeaf(spec, f"L{counter[0]}", parent, label or "?", run, path_outputs)
        run.states.append(leaf)
        # A leaf's write reaches the root only through every ancestor's output keys.
        allowed = set(KEYS)
        for outputs in path_outputs:
            allowed &= outputs
        run.writers[leaf.leaf_id] = tuple(sorted(allowed))
        return leaf
    inner_path = path_outputs + [set(spec.outputs)] if parent is not None else path_outputs
    if isinstance(spec, MachineSpec):
        container: Any = smach.StateMachine(OUTCOMES, spec.inputs, spec.outputs)
        with container:
            for i, child in enumerate(spec.children):
                state = build(child, run, f"C{i}", container, inner_path, counter)
                smach.StateMachine.add(f"C{i}", state,
                                       {**spec.targets[i], "preempted": "preempted"})
        kind = "machine"
    elif isinstance(spec, ConcurrenceSpec):
        container = smach.Concurrence(OUTCOMES, "a", spec.inputs, spec.outputs,
                                      outcome_map=spec.outcome_map)
        with container:
            for i, child in enumerate(spec.children):
                smach.Concurrence.add(f"C{i}", build(child, run, f"C{i}", container,
                                                     inner_path, counter))
        kind = "concurrence"
    else:
        container = smach.Iterator(OUTCOMES, spec.inputs, spec.outputs, it=range(spec.items),
                                   it_label="item", exhausted_outcome="a")
        with container:
            smach.Iterator.set_contained_state(
                "BODY", build(spec.child, run, "BODY", container, inner_path, counter),
                loop_outcomes=["a"])
        kind = "iterator"
    observe(container, kind, label, parent, run)
    run.states.append(container)
    container._prop_kind = kind
    return container


def check_logs(run: Run) -> None:
    for container in run.states:
        kind = getattr(container, "_prop_kind", None)
        if kind is None:
            continue
        events = run.logs.get(id(container), [])
        # Split into executions (an Iterator body may run several times).
        runs: list[list[tuple[Any, ...]]] = []
        for event in events:
            if event[0] == "start":
                runs.append([])
            if not runs:
                run.violations.append(f"{kind}: event {event} before start")
                return
            runs[-1].append(event)
        for execution in runs:
            check_execution(kind, container, execution, run)


def check_execution(kind: str, container: Any, ev: list[tuple[Any, ...]], run: Run) -> None:
    where = f"{kind} {list(container.get_children())}"
    if ev[0][0] != "start" or ev[-1][0] != "end" or [e[0] for e in ev].count("end") != 1:
        run.violations.append(f"{where}: bad start/end order {ev}")
        return
    body = ev[1:-1]
    if kind in ("machine", "iterator"):
        expect_run = container.get_initial_states()[0] if kind == "iterator" else ev[0][1][0]
        if kind == "machine" and ev[0][1] != container.get_initial_states():
            run.violations.append(f"{where}: start cb told {ev[0][1]}")
        # run(initial), then (trans(X), run(X))*
        expected_kind = "run"
        last = None
        for event in body:
            if event[0] != expected_kind:
                run.violations.append(f"{where}: expected {expected_kind}, got {event} in {ev}")
                return
            if event[0] == "run":
                if event[1] != expect_run:
                    run.violations.append(f"{where}: ran {event[1]}, expected {expect_run}")
                last = event[1]
                expected_kind = "trans"
            else:
                expect_run = event[1][0]
                expected_kind = "run"
        if kind == "machine" and last is not None and ev[-1][1] != [last]:
            run.violations.append(f"{where}: terminal states {ev[-1][1]} but last ran {last}")
    else:
        ran = sorted(e[1] for e in body if e[0] == "run")
        if ran != sorted(container.get_children()):
            run.violations.append(f"{where}: children ran {ran}")
        # the transition callbacks run as each child starts and as it ends (as upstream), so
        # twice per child, the active children never more than all, and none at the last
        remaining = [len(e[1]) for e in body if e[0] == "trans"]
        n = len(container.get_children())
        if len(remaining) != 2 * n or remaining[-1] != 0 or max(remaining, default=0) > n:
            run.violations.append(f"{where}: active counts at transitions {remaining}")


def execute(spec: MachineSpec, trigger: tuple[int, int, bool] | None = None) -> tuple[Run, Any]:
    run = Run()
    saved = current_loggers()
    quiet = lambda msg: None  # noqa: E731
    smach.set_loggers(quiet, quiet, quiet, quiet)
    try:
        root = build(spec, run, None, None, [], [0])
        run.root = root
        if trigger is not None:
            leaves_ids = sorted(run.writers, key=lambda x: int(x[1:]))
            run.trigger = (leaves_ids[trigger[0] % len(leaves_ids)], trigger[1], trigger[2])
        outcome = root.execute()
    finally:
        smach.set_loggers(*saved)
    return run, outcome


@PROPERTY_SETTINGS
@given(root_specs)
def test_random_machines_end_in_declared_outcomes_with_ordered_callbacks(spec: MachineSpec
                                                                         ) -> None:
    run, outcome = execute(spec)
    assert outcome in ("a", "b")  # nothing preempts these runs
    check_logs(run)
    assert run.violations == []


@PROPERTY_SETTINGS
@given(root_specs)
def test_userdata_flows_only_through_declared_keys(spec: MachineSpec) -> None:
    run, _ = execute(spec)
    assert run.violations == []
    root = run.root
    for key in root.userdata.keys():
        writer = root.userdata[key]
        assert key in run.writers[writer], (key, writer, run.writers[writer])


@PROPERTY_SETTINGS
@given(root_specs, st.integers(0, 20), st.integers(1, 2), st.booleans())
def test_preempt_at_any_point_ends_with_preempted_and_runs_nothing_further(
        spec: MachineSpec, leaf: int, visit: int, service: bool) -> None:
    run, outcome = execute(spec, (leaf, visit, service))
    if run.preempt_issued:
        assert outcome == "preempted"
    else:
        assert outcome in ("a", "b")
    check_logs(run)
    assert run.violations == []
    flagged = [s for s in run.states if s.preempt_requested()]
    assert flagged == []  # every preempt was serviced or withdrawn
