"""Find people against fake servers: "a person" is anyone but the operator, and a named
person is that one, operator included."""

from __future__ import annotations

from typing import Any

import pytest

pytest.importorskip("rclpy")

import smach_compat as smach  # noqa: E402
from gpsr_interfaces.msg import Detection  # noqa: E402
from states import action_state as A  # noqa: E402
from states.find_people import FindPeopleState  # noqa: E402
from world_model.arena import Pose2D  # noqa: E402
from world_model.world import OPERATOR  # noqa: E402

from .conftest import Rig, succeed  # noqa: E402

pytestmark = pytest.mark.timeout(60)


def seen(*names: str) -> Any:
    return succeed(detections=[Detection(name=n, kind="person", x=1.0 + i, y=1.0, room="living_room",
                                         face_visible=True, confidence=1.0) for i, n in enumerate(names)])


def _find(rig: Rig, name: str = "") -> FindPeopleState:
    rig.world.set_robot_pose(Pose2D(0.0, 1.0, 0.0), 1.0)
    state = FindPeopleState(rig.ctx, name=name, room="living_room")
    state.execute(smach.UserData())
    return state


def test_anyone_is_not_the_operator(rig: Rig) -> None:
    rig.fake.script["find_people"] = [seen(OPERATOR, "james")]
    state = _find(rig)
    assert state.record.outcome == A.SUCCEEDED and state.found == "james"


def test_anyone_is_the_first_one_seen_not_the_last(rig: Rig) -> None:
    # a named one before a stranger, but of two named ones the first: the second is not "them"
    rig.fake.script["find_people"] = [seen("", "james", "anna")]
    state = _find(rig)
    assert state.record.outcome == A.SUCCEEDED and state.found == "james"


def test_the_operator_alone_is_nobody_found(rig: Rig) -> None:
    rig.fake.script["find_people"] = [seen(OPERATOR)]
    state = _find(rig)
    assert state.record.outcome == A.ABORTED and state.record.reason == "NOT_FOUND"
    assert state.found is None


def test_the_operator_asked_for_by_name_is_found(rig: Rig) -> None:
    rig.fake.script["find_people"] = [seen(OPERATOR, "james")]
    state = _find(rig, name=OPERATOR)
    assert state.record.outcome == A.SUCCEEDED and state.found == OPERATOR


def test_a_gesture_seen_is_believed_as_its_canonical_value(rig: Rig) -> None:
    # perception says the value with spaces; the belief holds it as `Gesture` spells it
    rig.fake.script["find_people"] = [succeed(detections=[
        Detection(name="james", kind="person", x=1.0, y=1.0, room="living_room", gesture="raising left arm",
                  face_visible=True, confidence=1.0)])]
    rig.world.set_robot_pose(Pose2D(0.0, 1.0, 0.0), 1.0)
    state = FindPeopleState(rig.ctx, gesture="raising_left_arm", room="living_room")
    state.execute(smach.UserData())
    assert state.record.outcome == A.SUCCEEDED and state.found == "james"
    item = rig.world.item("james")
    assert item is not None and item.attributes["gesture"] == "raising_left_arm"
