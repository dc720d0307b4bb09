"""UserData, remapping, read-only inputs and the container boundary."""

from __future__ import annotations

import copy
import pickle
from dataclasses import dataclass
from typing import Any

import pytest

import smach_compat as smach

from .conftest import UPSTREAM, Returns, builtin_only


@dataclass
class Pose:
    x: float = 0.0


def test_userdata_is_an_attribute_bag() -> None:
    ud = smach.UserData()
    ud.x = 1
    ud["y"] = 2
    assert ud.x == 1 and ud["y"] == 2 and "x" in ud and "z" not in ud
    assert sorted(ud.keys()) == ["x", "y"]
    with pytest.raises(KeyError):
        _ = ud.z
    with pytest.raises(KeyError):
        _ = ud["z"]


@builtin_only("upstream raises a bare KeyError for a missing attribute, so getattr() with a "
              "default and hasattr() raise too (test with 'key in ud')")
def test_missing_userdata_attributes_work_with_getattr_defaults() -> None:
    ud = smach.UserData()
    assert getattr(ud, "z", None) is None and not hasattr(ud, "z")


def test_userdata_update() -> None:
    a = smach.UserData()
    a.x = [1]
    b = smach.UserData()
    b.update(a)
    assert b.x == [1]


def test_userdata_is_seeded_key_by_key() -> None:
    # Both backends. Upstream's update() takes only another UserData (it reads its _data):
    # not a dict, not a Remapper; setting each key works everywhere.
    ud = smach.UserData()
    for key, value in {"a": 1, "b": [2]}.items():
        ud[key] = value
    assert (ud.a, ud.b) == (1, [2])
    if UPSTREAM:
        with pytest.raises(AttributeError):
            ud.update({"c": 3})
    else:
        ud.update({"c": 3})  # the core takes any mapping
        assert ud.c == 3


@builtin_only("upstream's UserData holds threading locks: it neither pickles nor deepcopies")
def test_userdata_copies() -> None:
    a = smach.UserData()
    a.x = [1]
    c = copy.deepcopy(a)
    assert c.x == [1] and c.x is not a.x
    assert pickle.loads(pickle.dumps(a)).x == [1]


def test_remapper_shows_only_declared_keys_renamed() -> None:
    ud = smach.UserData()
    ud.parent_in, ud.other = 1, 2
    view = smach.Remapper(ud, ["child_in"], ["child_out"],
                          {"child_in": "parent_in", "child_out": "parent_out"})
    assert view.child_in == 1
    view.child_out = 5
    assert ud.parent_out == 5
    assert "child_in" in view and "other" not in view


def test_reading_an_undeclared_key_raises_invalid_user_code() -> None:
    ud = smach.UserData()
    ud.secret = 1
    view = smach.Remapper(ud, ["a"], [], {})
    with pytest.raises(smach.InvalidUserCodeError, match="secret"):
        _ = view.secret


def test_reading_a_declared_absent_key_raises_key_error() -> None:
    view = smach.Remapper(smach.UserData(), ["a"], [], {})
    with pytest.raises(KeyError):
        _ = view.a


class Sneaky(smach.State):
    def __init__(self) -> None:
        smach.State.__init__(self, outcomes=["done"], output_keys=["ok"])

    def execute(self, ud: Any) -> str:
        ud.sneaky = 1
        ud.ok = 2
        return "done"


def test_a_write_to_an_undeclared_key_never_reaches_the_parent() -> None:
    # Both backends; the core raises (below), upstream logs an error and drops the value.
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("WRITER", Sneaky())
    try:
        sm.execute()
    except smach.InvalidUserCodeError:
        pass
    assert "sneaky" not in sm.userdata


@builtin_only("fix: upstream logs an error and drops the value")
def test_writing_an_undeclared_key_raises_naming_key_and_state() -> None:
    class Writer(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"], output_keys=["ok"])

        def execute(self, ud: Any) -> str:
            ud.sneaky = 1
            return "done"

    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("WRITER", Writer())
    with pytest.raises(smach.InvalidUserCodeError, match=r"WRITER.*sneaky|sneaky.*WRITER"):
        sm.execute()
    assert "sneaky" not in sm.userdata


def test_input_only_object_attributes_read_alike() -> None:
    # Both backends; upstream hands the object out wrapped in its Const (see below).
    seen: list[Any] = []

    class Reader(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"], input_keys=["pose"])

        def execute(self, ud: Any) -> str:
            seen.append(ud.pose.x)
            return "done"

    sm = smach.StateMachine(outcomes=["done"])
    sm.userdata.pose = Pose(1.5)
    with sm:
        smach.StateMachine.add("READER", Reader())
    assert sm.execute() == "done" and seen == [1.5]


class Search:
    """An object a state works with through its methods."""

    def __init__(self) -> None:
        self.looked: list[str] = []

    def look(self, where: str) -> int:
        self.looked.append(where)
        return len(self.looked)


def test_methods_of_an_io_key_object_work_and_change_the_parents() -> None:
    # Both backends: call methods on (and check the type of) objects of io or output keys.
    class Looks(smach.State):
        def __init__(self, keys: dict[str, list[str]]) -> None:
            smach.State.__init__(self, outcomes=["done"], **keys)

        def execute(self, ud: Any) -> str:
            assert isinstance(ud.search, Search)
            ud.search.look("kitchen")
            return "done"

    sm = smach.StateMachine(outcomes=["done"])
    sm.userdata.search = Search()
    with sm:
        smach.StateMachine.add("LOOKS", Looks({"io_keys": ["search"]}))
    assert sm.execute() == "done" and sm.userdata.search.looked == ["kitchen"]


def test_methods_of_an_input_only_object_fail_on_upstream() -> None:
    # Pins the difference: upstream wraps an input-only object in its Const, whose
    # attributes are wrapped too, so a method comes back as an uncallable Const.
    ud = smach.UserData()
    ud.search = Search()
    view = smach.Remapper(ud, ["search"], [], {})
    if UPSTREAM:
        assert not isinstance(view.search, Search) and view.search != ud.search
        with pytest.raises(TypeError, match="not callable"):
            view.search.look("kitchen")
    else:  # the core's read-only view passes isinstance, ==, and calls
        assert isinstance(view.search, Search) and view.search == ud.search
        assert view.search.look("kitchen") == 1


@builtin_only("fix: upstream's Const guard silently loses the write; and upstream hands an "
              "input-only object out wrapped in Const, so isinstance() and == on it fail")
def test_input_only_object_attributes_are_read_only() -> None:
    ud = smach.UserData()
    ud.pose = Pose(1.0)
    view = smach.Remapper(ud, ["pose"], [], {}, "READER")
    assert view.pose.x == 1.0 and isinstance(view.pose, Pose)
    with pytest.raises(smach.InvalidUserCodeError, match="pose"):
        view.pose.x = 2.0
    assert ud.pose.x == 1.0


def test_io_key_objects_are_writable() -> None:
    ud = smach.UserData()
    ud.pose = Pose(1.0)
    view = smach.Remapper(ud, ["pose"], ["pose"], {})
    view.pose.x = 3.0
    assert ud.pose.x == 3.0


def test_input_only_lists_and_dicts_stay_mutable_as_upstream() -> None:
    ud = smach.UserData()
    ud.items, ud.table = [1], {"a": 1}
    view = smach.Remapper(ud, ["items", "table"], [], {})
    view.items.append(2)
    view.table["b"] = 2
    assert ud.items == [1, 2] and ud.table == {"a": 1, "b": 2}


def test_nested_container_sees_only_its_input_keys_and_copies_out_its_outputs() -> None:
    seen: dict[str, Any] = {}

    class Peek(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"], input_keys=["a"],
                                 output_keys=["result", "scratch"])

        def execute(self, ud: Any) -> str:
            seen["a"] = ud.a
            ud.result = ud.a * 10
            ud.scratch = "internal"
            return "done"

    inner = smach.StateMachine(outcomes=["done"], input_keys=["a"], output_keys=["result"])
    with inner:
        smach.StateMachine.add("PEEK", Peek())
    outer = smach.StateMachine(outcomes=["done"])
    outer.userdata.a, outer.userdata.b = 4, 5
    with outer:
        smach.StateMachine.add("INNER", inner)
    assert outer.execute() == "done"
    assert seen == {"a": 4}
    assert outer.userdata.result == 40
    assert "scratch" not in outer.userdata and "b" not in inner.userdata


def test_remapping_renames_between_parent_and_child() -> None:
    class Double(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"], input_keys=["x"], output_keys=["y"])

        def execute(self, ud: Any) -> str:
            ud.y = ud.x * 2
            return "done"

    sm = smach.StateMachine(outcomes=["done"])
    sm.userdata.value = 21
    with sm:
        smach.StateMachine.add("D", Double(), remapping={"x": "value", "y": "answer"})
    sm.execute()
    assert sm.userdata.answer == 42 and "y" not in sm.userdata


def test_exception_reading_absent_key_is_wrapped_in_run() -> None:
    # upstream raises it inside the except clause (implicit chaining), the core from it
    class Reader(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"], input_keys=["missing"])

        def execute(self, ud: Any) -> str:
            return str(ud.missing)

    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("R", Reader())
    with pytest.raises(smach.InvalidUserCodeError) as info:
        sm.execute()
    assert isinstance(info.value.__cause__ or info.value.__context__, KeyError)


def test_returns_helper_is_usable() -> None:
    assert Returns("x").execute(smach.UserData()) == "x"
