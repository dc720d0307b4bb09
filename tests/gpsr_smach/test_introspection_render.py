"""to_text / to_dot render any machine tree, with active states marked."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from pathlib import Path
from typing import Any

import smach_compat as smach
from gpsr_smach.introspection import to_dot, to_text

#: Upstream keeps outcomes in sets, so renders sort them there (declaration order on the core).
UPSTREAM = smach.BACKEND == "upstream"


class Returns(smach.State):
    def __init__(self, outcome: str, outcomes: list[str] | None = None) -> None:
        smach.State.__init__(self, outcomes=outcomes or [outcome])
        self.outcome = outcome

    def execute(self, ud: Any) -> str:
        return self.outcome


def sample_machine() -> smach.StateMachine:
    sm = smach.StateMachine(outcomes=["succeeded", "aborted"])
    with sm:
        smach.StateMachine.add("NAVIGATE", Returns("succeeded", ["succeeded", "aborted"]),
                               {"succeeded": "PICK"})
        pick = smach.StateMachine(outcomes=["done"])
        with pick:
            smach.StateMachine.add("GRASP", Returns("done"))
        smach.StateMachine.add("PICK", pick, {"done": "TOGETHER"})
        together = smach.Concurrence(["succeeded", "aborted"], "aborted",
                                     outcome_map={"succeeded": {"SAY": "done", "LOOK": "done"}})
        with together:
            smach.Concurrence.add("SAY", Returns("done"))
            smach.Concurrence.add("LOOK", Returns("done"))
        smach.StateMachine.add("TOGETHER", together)
        loop = smach.Iterator(["done"], [], [], it=[1, 2], exhausted_outcome="done")
        with loop:
            smach.Iterator.set_contained_state("TRY", Returns("again"), loop_outcomes=["again"])
    return sm


def test_text_lists_nested_containers_states_and_labelled_transitions() -> None:
    text = to_text(sample_machine(), name="ROOT")
    lines = text.splitlines()
    outcomes = "aborted, succeeded" if UPSTREAM else "succeeded, aborted"
    assert lines[0] == f"ROOT <StateMachine> outcomes: {outcomes}"
    assert "  - NAVIGATE <Returns> (initial)" in lines
    assert "      succeeded -> PICK" in lines
    assert "      aborted -> [aborted]" in lines  # unmapped: falls to the same-named outcome
    assert "  - PICK <StateMachine> outcomes: done" in lines
    assert "      - GRASP <Returns> (initial)" in lines  # nested one level deeper
    assert "          done -> [succeeded]" in lines  # Concurrence child -> container outcome


def test_text_marks_active_states_while_running() -> None:
    seen: list[str] = []
    release = threading.Event()
    sm = smach.StateMachine(outcomes=["done"])

    class Snapshot(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            seen.append(to_text(sm))
            return "done"

    inner = smach.StateMachine(outcomes=["done"])
    with inner:
        smach.StateMachine.add("SNAP", Snapshot())
    with sm:
        smach.StateMachine.add("FIRST", Returns("next"), {"next": "INNER"})
        smach.StateMachine.add("INNER", inner)
    sm.execute()
    release.set()
    text = seen[0]
    assert "* INNER <StateMachine> outcomes: done (active)" in text
    assert "* SNAP <Snapshot> (initial) (active)" in text
    assert "- FIRST <Returns> (initial)" in text
    assert "(active)" not in to_text(sm)


def test_dot_has_clusters_nodes_outcomes_and_labelled_edges() -> None:
    dot = to_dot(sample_machine(), name="ROOT")
    assert dot.startswith('digraph "ROOT" {') and dot.rstrip().endswith("}")
    assert 'subgraph "cluster_ROOT/PICK"' in dot and 'subgraph "cluster_ROOT/TOGETHER"' in dot
    assert '"ROOT/NAVIGATE" [label="NAVIGATE", penwidth=2];' in dot
    assert '"ROOT/:succeeded" [label="succeeded"' in dot
    # An edge into a container points at its initial state, clipped at the cluster.
    assert ('"ROOT/NAVIGATE" -> "ROOT/PICK/GRASP" [label="succeeded", '
            'lhead="cluster_ROOT/PICK"];') in dot
    # An edge out of a container leaves from its outcome node.
    assert '"ROOT/PICK/:done" -> "ROOT/TOGETHER/SAY"' in dot
    assert '"ROOT/TOGETHER/SAY" -> "ROOT/TOGETHER/:succeeded" [label="done"];' in dot
    assert dot.count("{") == dot.count("}")


def test_dot_fills_active_states() -> None:
    seen: list[str] = []
    sm = smach.StateMachine(outcomes=["done"])

    class Snapshot(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            seen.append(to_dot(sm))
            return "done"

    with sm:
        smach.StateMachine.add("SNAP", Snapshot())
    sm.execute()
    assert '"SM_ROOT/SNAP" [label="SNAP", style="rounded,filled", fillcolor=gold' in seen[0]
    assert "fillcolor=gold" not in to_dot(sm)


def test_quotes_in_labels_are_escaped() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add('SAY "hi"', Returns("done"))
    assert '"SM_ROOT/SAY \\"hi\\""' in to_dot(sm)


def test_a_machine_renders_the_same_in_every_process() -> None:
    """Even on upstream, whose outcome sets change order with the process's hash seed."""
    code = ("import sys; sys.path.insert(0, 'tests/gpsr_smach');"
            "import test_introspection_render as t; from gpsr_smach.introspection import *;"
            "m = t.sample_machine(); print(to_text(m, 'ROOT') + to_dot(m, 'ROOT'))")
    root = Path(__file__).resolve().parents[2]
    renders = set()
    for seed in ("1", "2", "3"):
        env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(root)}
        done = subprocess.run([sys.executable, "-c", code], cwd=root, env=env,
                              capture_output=True, text=True, timeout=60)
        assert done.returncode == 0, done.stderr
        renders.add(done.stdout)
    assert len(renders) == 1
