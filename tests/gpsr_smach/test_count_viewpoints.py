"""A count from more than one view: with the viewpoints on, the count's machine drives to
other views of the place and counts again (CHOOSE_VIEW, GO_TO_OTHER_VIEW, COUNT_AGAIN),
and the number told is the world model's merged count; with recovery off it counts once.
The machines run on the fake in-process skill servers (tests/states/conftest.py)."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import pytest

import smach_compat as smach
from gpsr_smach.behaviours import Behaviours
from gpsr_smach.decomposition import Subtask
from gpsr_smach.plan_context import PlanContext, TaskRun
from gpsr_smach.recovery.counting import object_count_views, people_count_views
from gpsr_smach.subtasks import BuildEnv, PlanKey, build
from states.action_state import STEP_KEY
from tests.gpsr_smach.test_compiler_plans import FakeContext
from world_model.arena import Pose2D, load_arena
from world_model.beliefs import Counting
from world_model.queries import count_at
from world_model.world import WorldModel

ON_VIEWS = ["COUNT_OBJECTS_ATTEMPTS", "CHOOSE_VIEW", "GO_TO_OTHER_VIEW_ATTEMPTS", "COUNT_AGAIN_ATTEMPTS", "COUNTED"]
OFF = Behaviours.from_params({"recovery": False})


def env_with(ctx: Any, behaviours: Behaviours) -> BuildEnv:
    task = SimpleNamespace(step=1, action_type="count_objects", params=[])
    return BuildEnv(ctx, behaviours, PlanContext([task]), TaskRun(task, "STEP_1_COUNT_OBJECTS"))


def fake_ctx() -> Any:
    return FakeContext(WorldModel(load_arena("leipzig_2016")))


# ---------------------------------------------------------------------------- the machines


def test_with_recovery_the_count_looks_from_other_views() -> None:
    _, objects = build(env_with(fake_ctx(), Behaviours()), Subtask("count-objects", ("bookcase", "drinks")))
    assert list(objects.get_children()) == ON_VIEWS
    _, people = build(env_with(fake_ctx(), Behaviours()), Subtask("count-people", ("kitchen", "sitting")))
    assert list(people.get_children()) == ["COUNT_PEOPLE_ATTEMPTS", "CHOOSE_VIEW", "GO_TO_OTHER_VIEW_ATTEMPTS",
                                           "COUNT_AGAIN_ATTEMPTS", "COUNTED"]


@pytest.mark.parametrize("behaviours", [OFF, Behaviours(viewpoints=False), Behaviours(retries=False)])
def test_without_viewpoints_or_retries_the_count_looks_once(behaviours: Behaviours) -> None:
    _, objects = build(env_with(fake_ctx(), behaviours), Subtask("count-objects", ("bookcase", "drinks")))
    assert list(objects.get_children()) == ["COUNT_OBJECTS_ATTEMPTS", "COUNTED"]
    _, people = build(env_with(fake_ctx(), behaviours), Subtask("count-people", ("kitchen",)))
    assert list(people.get_children()) == ["COUNT_PEOPLE_ATTEMPTS", "COUNTED"]


def test_the_other_views_of_a_placement_and_a_room() -> None:
    arena = load_arena("leipzig_2016")
    table = arena.locations["kitchen_table"]
    views = object_count_views(arena, "kitchen_table", 3)
    assert len(views) == 2 and all(v.distance_to(table.stand_pose) > 0.3 for v in views)
    assert object_count_views(arena, "kitchen_table", 1) == views[:1]
    assert object_count_views(arena, "kitchen_table", 0) == []
    for room in arena.rooms:  # each room has at least one other view, inside it, within the slots
        seen = people_count_views(arena, room, None, 3)
        assert 1 <= len(seen) <= 3, room
        assert all(arena.room_at(v.point) == room for v in seen), (room, seen)


# ---------------------------------------------------------------------------- on fake skills

pytest.importorskip("rclpy")
from tests.states.conftest import Rig, succeed  # noqa: E402
from tests.states.conftest import rig as rig  # noqa: E402,F401  (the fixture)


def detection(name: str, kind: str, x: float, y: float, location: str = "", room: str = "") -> Any:
    from gpsr_interfaces.msg import Detection
    return Detection(name=name, kind=kind, x=x, y=y, location=location, room=room)


def run_count(rig: Rig, behaviours: Behaviours, sub: Subtask) -> tuple[str, str]:
    env = env_with(rig.ctx, behaviours)
    _, state = build(env, sub)
    ud = smach.UserData()
    ud[PlanKey.ANSWER], ud[STEP_KEY] = "", 1
    outcome = state.execute(ud)
    return str(outcome), str(ud[PlanKey.ANSWER])


def looks(*views: list[Any]) -> list[Any]:
    return [succeed(count=len(v), detections=v) for v in views]


def test_the_objects_any_view_saw_count_once(rig: Rig) -> None:
    coke, beer, tea = (detection(n, "object", x, 7.5, "bookcase") for n, x in (("coke", 3.2), ("beer", 3.5),
                                                                              ("tea", 3.8)))
    rig.fake.script["count_objects"] = looks([coke, beer], [beer, tea], [tea])
    outcome, answer = run_count(rig, Behaviours(), Subtask("count-objects", ("bookcase", "drinks")))
    assert (outcome, answer) == ("succeeded", "I counted 3 drinks on the bookcase.")
    views = object_count_views(rig.world.arena, "bookcase", 3)
    driven = [c for g in rig.fake.goals["navigate"] for c in (g.x, g.y)]
    assert driven == pytest.approx([c for v in views for c in (v.x, v.y)])
    assert len(rig.fake.goals["count_objects"]) == 1 + len(views)
    record = count_at(rig.world, "bookcase", Counting.objects("drinks"))
    assert record.count == 3 and record.looks == 3


def test_what_only_an_earlier_count_saw_is_not_told(rig: Rig) -> None:
    from world_model.beliefs import Counted
    rig.world.counted("bookcase", Counting.objects("drinks"), [Counted("milk", 4.4, 7.5)], 1.0)
    rig.world.set_robot_pose(Pose2D(3.1, 6.5, 1.57), 5.0)   # later: the milk has gone since
    coke, beer = detection("coke", "object", 3.2, 7.5, "bookcase"), detection("beer", "object", 3.5, 7.5, "bookcase")
    rig.fake.script["count_objects"] = looks([coke], [beer], [coke])
    outcome, answer = run_count(rig, Behaviours(), Subtask("count-objects", ("bookcase", "drinks")))
    assert (outcome, answer) == ("succeeded", "I counted 2 drinks on the bookcase.")
    assert count_at(rig.world, "bookcase", Counting.objects("drinks")).count == 3   # the record keeps all it saw


def test_a_view_it_cannot_reach_leaves_the_count_as_it_was(rig: Rig) -> None:
    from tests.states.conftest import abort
    coke, beer = detection("coke", "object", 3.2, 7.5, "bookcase"), detection("beer", "object", 3.5, 7.5, "bookcase")
    rig.fake.script["count_objects"] = looks([coke], [beer])
    rig.fake.script["navigate"] = [abort("UNREACHABLE", "no way")] * 4 + [succeed()]
    outcome, answer = run_count(rig, Behaviours(), Subtask("count-objects", ("bookcase", "drinks")))
    assert (outcome, answer) == ("succeeded", "I counted 2 drinks on the bookcase.")
    assert len(rig.fake.goals["count_objects"]) == 2   # the first view's look, the second view's


def test_without_recovery_the_first_view_is_the_answer(rig: Rig) -> None:
    coke = detection("coke", "object", 3.2, 7.5, "bookcase")
    rig.fake.script["count_objects"] = looks([coke], [coke, detection("tea", "object", 3.8, 7.5, "bookcase")])
    outcome, answer = run_count(rig, OFF, Subtask("count-objects", ("bookcase", "drinks")))
    assert (outcome, answer) == ("succeeded", "I counted one drink on the bookcase.")
    assert len(rig.fake.goals["count_objects"]) == 1 and not rig.fake.goals.get("navigate")


def test_a_person_two_views_show_counts_once(rig: Rig) -> None:
    here = detection("", "person", 1.0, 6.5, room="kitchen")
    moved_a_little = detection("", "person", 1.1, 6.6, room="kitchen")
    other = detection("", "person", 2.5, 7.5, room="kitchen")
    rig.fake.script["count_people"] = looks([here], [moved_a_little, other], [other])
    outcome, answer = run_count(rig, Behaviours(), Subtask("count-people", ("kitchen",)))
    assert (outcome, answer) == ("succeeded", "I counted 2 people in the kitchen.")
    views = len(rig.fake.goals.get("navigate", []))
    assert views >= 1 and len(rig.fake.goals["count_people"]) == 1 + views
