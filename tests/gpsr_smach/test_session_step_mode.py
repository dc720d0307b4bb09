"""Step mode on plain smach machines: pause before each state, step one, run freely."""

from __future__ import annotations

import threading
import time

import smach_compat as smach
from gpsr_smach.step_mode import StepController, enable_stepping


class Mark(smach.State):
    def __init__(self, log: list[str], name: str) -> None:
        super().__init__(outcomes=["done"])
        self.log, self.name = log, name

    def execute(self, ud):
        self.log.append(self.name)
        return "done"


def machine(log: list[str]) -> smach.StateMachine:
    inner = smach.StateMachine(outcomes=["done"])
    with inner:
        smach.StateMachine.add("B1", Mark(log, "B1"), transitions={"done": "B2"})
        smach.StateMachine.add("B2", Mark(log, "B2"), transitions={"done": "done"})
    sm = smach.StateMachine(outcomes=["finished"])
    with sm:
        smach.StateMachine.add("A", Mark(log, "A"), transitions={"done": "B"})
        smach.StateMachine.add("B", inner, transitions={"done": "C"})
        smach.StateMachine.add("C", Mark(log, "C"), transitions={"done": "finished"})
    return sm


def wait_for(pred, timeout=5.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(0.01)
    return False


def test_running_freely_changes_nothing():
    log: list[str] = []
    sm = machine(log)
    ctl = StepController()
    enable_stepping(sm, ctl)
    assert sm.execute() == "finished"
    assert log == ["A", "B1", "B2", "C"]
    assert ctl.history == ["SM_ROOT/A", "SM_ROOT/B", "SM_ROOT/B/B1", "SM_ROOT/B/B2", "SM_ROOT/C"]


def test_pause_step_and_run():
    log: list[str] = []
    sm = machine(log)
    ctl = StepController(paused=True)
    enable_stepping(sm, ctl)
    result: list[str] = []
    t = threading.Thread(target=lambda: result.append(sm.execute()), daemon=True)
    t.start()
    assert wait_for(lambda: ctl.waiting_at == "SM_ROOT/A")
    assert log == []
    assert ctl.command("status").next_state == "SM_ROOT/A"
    reply = ctl.command("step")
    assert reply.success and reply.paused
    assert wait_for(lambda: ctl.waiting_at == "SM_ROOT/B")
    assert log == ["A"]
    ctl.command("step")  # into the container, which pauses before its first child
    assert wait_for(lambda: ctl.waiting_at == "SM_ROOT/B/B1")
    assert log == ["A"]
    reply = ctl.command("run")
    assert not reply.paused
    t.join(5)
    assert result == ["finished"] and log == ["A", "B1", "B2", "C"]


def test_pause_while_running_and_unknown_commands():
    ctl = StepController()
    assert not ctl.command("jump").success
    assert ctl.command("pause").paused
    assert not ctl.command("run").paused


def test_preempt_lets_a_paused_state_go():
    log: list[str] = []
    sm = machine(log)
    ctl = StepController(paused=True)
    enable_stepping(sm, ctl)
    result: list[object] = []
    t = threading.Thread(target=lambda: result.append(sm.execute()), daemon=True)
    t.start()
    assert wait_for(lambda: ctl.waiting_at == "SM_ROOT/A")
    sm.request_preempt()
    ctl.release()
    t.join(5)
    assert not t.is_alive()


def test_remove_restores_the_states():
    log: list[str] = []
    sm = machine(log)
    ctl = StepController(paused=True)
    stepping = enable_stepping(sm, ctl)
    stepping.remove()
    assert sm.execute() == "finished"
    assert ctl.history == []
