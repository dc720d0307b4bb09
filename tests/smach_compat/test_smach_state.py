"""State and CBState: declarations, cooperative preemption, cb_interface."""

from __future__ import annotations

from typing import Any

import pytest

import smach_compat as smach


def test_io_keys_count_as_input_and_output() -> None:
    s = smach.State(outcomes=["a"], input_keys=["i"], output_keys=["o"], io_keys=["x"])
    assert set(s.get_registered_input_keys()) == {"i", "x"}
    assert set(s.get_registered_output_keys()) == {"o", "x"}
    assert tuple(s.get_registered_outcomes()) == ("a",)


def test_register_methods_extend_declarations() -> None:
    s = smach.State()
    s.register_outcomes(["a", "b"])
    s.register_input_keys(["i"])
    s.register_output_keys(["o"])
    s.register_io_keys(["x"])
    assert set(s.get_registered_outcomes()) == {"a", "b"}
    assert set(s.get_registered_input_keys()) == {"i", "x"}
    assert set(s.get_registered_output_keys()) == {"o", "x"}


def test_preempt_methods_only_touch_a_flag() -> None:
    s = smach.State(outcomes=["a"])
    assert not s.preempt_requested()
    s.request_preempt()
    assert s.preempt_requested()
    s.service_preempt()
    assert not s.preempt_requested()
    s.request_preempt()
    s.recall_preempt()
    assert not s.preempt_requested()


def test_base_execute_must_be_overridden() -> None:
    with pytest.raises(NotImplementedError):
        smach.State(outcomes=["a"]).execute(smach.UserData())


def test_outcomes_as_a_bare_string_is_rejected() -> None:
    with pytest.raises(smach.InvalidStateError):
        smach.State(outcomes="done")  # type: ignore[arg-type]


def test_cbstate_calls_cb_with_args_and_kwargs() -> None:
    seen: list[Any] = []

    def cb(ud: Any, a: int, b: int = 0) -> str:
        seen.append((a, b))
        return "done"

    s = smach.CBState(cb, cb_args=[1], cb_kwargs={"b": 2}, outcomes=["done"])
    assert s.execute(smach.UserData()) == "done"
    assert seen == [(1, 2)]


@smach.cb_interface(outcomes=["ok"], input_keys=["i"], output_keys=["o"], io_keys=["x"])
def decorated(ud: Any) -> str:
    return "ok"


def test_cb_interface_declarations_merge_and_keep_io_keys() -> None:
    s = smach.CBState(decorated, outcomes=["extra"], input_keys=["j"])
    assert set(s.get_registered_outcomes()) == {"ok", "extra"}
    assert set(s.get_registered_input_keys()) == {"i", "j", "x"}
    assert set(s.get_registered_output_keys()) == {"o", "x"}  # fix: io_keys kept


def test_cb_interface_on_a_method_binds() -> None:
    class Robot:
        def __init__(self) -> None:
            self.calls = 0

        @smach.cb_interface(outcomes=["moved"])
        def move(self, ud: Any) -> str:
            self.calls += 1
            return "moved"

    robot = Robot()
    s = smach.CBState(robot.move)
    assert s.get_registered_outcomes() == ("moved",)
    assert s.execute(smach.UserData()) == "moved" and robot.calls == 1


def test_exceptions_share_one_base() -> None:
    for cls in (smach.InvalidStateError, smach.InvalidTransitionError,
                smach.InvalidUserCodeError, smach.InvalidConstructionError):
        assert issubclass(cls, smach.SmachError)
