"""State and CBState: declarations, cooperative preemption, cb_interface."""

from __future__ import annotations

from typing import Any

import pytest

import smach_compat as smach

from .conftest import UPSTREAM, builtin_only


def test_io_keys_count_as_input_and_output() -> None:
    s = smach.State(outcomes=["a"], input_keys=["i"], output_keys=["o"], io_keys=["x"])
    assert set(s.get_registered_input_keys()) == {"i", "x"}
    assert set(s.get_registered_output_keys()) == {"o", "x"}
    assert tuple(s.get_registered_outcomes()) == ("a",)


def test_keys_given_as_lists() -> None:
    # Both backends take lists. Upstream concatenates input_keys + io_keys (and
    # output_keys + io_keys), so a tuple beside a list raises TypeError there.
    s = smach.State(outcomes=["a"], input_keys=["i"], output_keys=["o"], io_keys=[])
    assert set(s.get_registered_input_keys()) == {"i"}
    if UPSTREAM:
        with pytest.raises(TypeError):
            smach.State(outcomes=["a"], input_keys=("i",))
        with pytest.raises(TypeError):
            smach.StateMachine(outcomes=["a"], input_keys=("i",))
    else:  # the core takes any iterable
        assert smach.StateMachine(outcomes=("a",), input_keys=("i",)).get_registered_input_keys()


def test_registered_outcomes_as_a_set() -> None:
    # Both backends give the declared outcomes; only the core keeps their order (upstream
    # keeps a set, whose order changes from process to process).
    s = smach.State(outcomes=["succeeded", "failed", "preempted"])
    assert set(s.get_registered_outcomes()) == {"succeeded", "failed", "preempted"}
    if not UPSTREAM:
        assert s.get_registered_outcomes() == ("succeeded", "failed", "preempted")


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


@builtin_only("a guard of the core: upstream takes outcomes='done' as the outcomes "
              "'d', 'o', 'n', 'e'")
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


def test_cb_interface_declarations_merge() -> None:
    @smach.cb_interface(outcomes=["ok"], input_keys=["i"], output_keys=["o"])
    def decorated(ud: Any) -> str:
        return "ok"

    s = smach.CBState(decorated, outcomes=["extra"], input_keys=["j"])
    assert set(s.get_registered_outcomes()) == {"ok", "extra"}
    assert set(s.get_registered_input_keys()) == {"i", "j"}
    assert set(s.get_registered_output_keys()) == {"o"}
    assert s.execute(smach.UserData()) == "ok"


@builtin_only("fix: upstream's cb_interface drops io_keys (standalone-smach's does not "
              "even take the argument)")
def test_cb_interface_declarations_merge_and_keep_io_keys() -> None:
    @smach.cb_interface(outcomes=["ok"], input_keys=["i"], output_keys=["o"], io_keys=["x"])
    def decorated(ud: Any) -> str:
        return "ok"

    s = smach.CBState(decorated, outcomes=["extra"], input_keys=["j"])
    assert set(s.get_registered_outcomes()) == {"ok", "extra"}
    assert set(s.get_registered_input_keys()) == {"i", "j", "x"}
    assert set(s.get_registered_output_keys()) == {"o", "x"}  # fix: io_keys kept


@builtin_only("upstream's cb_interface object is no descriptor: on a method it does not "
              "bind, and the state calls it without self (decorate functions, not methods)")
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
    errors = (smach.InvalidStateError, smach.InvalidTransitionError,
              smach.InvalidUserCodeError, smach.InvalidConstructionError)
    # upstream does not export its base class (smach.exceptions.SmachError); the core does
    base = smach.InvalidStateError.__mro__[1] if UPSTREAM else smach.SmachError
    assert base is not Exception
    for cls in errors:
        assert issubclass(cls, base)
