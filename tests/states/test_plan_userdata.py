"""Plan data travels in userdata: the person one task found is the key ``person`` of the plan
machine, the next task reads it, and the introspection server publishes it (a running
plan's status carries non-empty ``local_data``); every attempt is a transition event."""

from __future__ import annotations

import json
import math
import threading
import time
from typing import Any

import pytest

pytest.importorskip("rclpy")

from gpsr_interfaces.msg import Detection, SmachContainerStatus  # noqa: E402
from gpsr_smach.compiler import PlanCompiler  # noqa: E402
from gpsr_smach.introspection.server import IntrospectionServer  # noqa: E402
from gpsr_smach.subtasks import PlanKey  # noqa: E402
from interpretation.actions import Role, action_for  # noqa: E402
from interpretation.tasks import Task, TaskList  # noqa: E402
from world_model.arena import Pose2D  # noqa: E402

from .conftest import STOP_WORK, Rig, abort, slow, succeed  # noqa: E402

pytestmark = pytest.mark.timeout(120)
WAIT_S = 30.0


def anna_seen() -> Any:
    return succeed(detections=[Detection(name="anna", kind="person", x=1.0, y=1.0, room="kitchen",
                                         face_visible=True, confidence=1.0)])


def test_the_person_found_is_plan_userdata_and_introspection_shows_it(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.fake.script["find_people"] = [anna_seen()]
    # the second task's drive is slow: the plan is still running when the status is read
    rig.fake.script["navigate"] = [succeed(), slow(20.0, succeed())]
    tasks = TaskList([Task(action_for(Role.FIND_PERSON), ("anna", "kitchen"), 1),
                      Task(action_for(Role.GO_TO_PLACE), ("bedroom",), 2)])
    plan = PlanCompiler(rig.ctx).compile(tasks)
    node = rig.ctx.node
    statuses: list[Any] = []
    lock = threading.Lock()

    def keep(msg: Any) -> None:
        with lock:
            statuses.append(msg)
    sub = node.create_subscription(SmachContainerStatus, "/plan_userdata_test/smach/container_status", keep, 100)
    server = IntrospectionServer(node, plan.machine, root_path="PLAN", prefix="/plan_userdata_test", period_s=0.2)
    server.start()
    outcome: list[str] = []
    runner = threading.Thread(target=lambda: outcome.append(plan.execute(None)), daemon=True)
    runner.start()

    def person_in_plan_status() -> dict[str, Any] | None:
        with lock:
            for msg in statuses:
                if msg.path == "PLAN" and msg.local_data:
                    data = json.loads(msg.local_data)
                    if data.get(PlanKey.PERSON) == "anna":
                        return dict(data)
        return None
    try:
        deadline = time.monotonic() + WAIT_S
        found = None
        while found is None and time.monotonic() < deadline:
            found = person_in_plan_status()
            time.sleep(0.05)
        assert found is not None, "no status of the running plan carried the person found"
        assert found[PlanKey.PERSON_FOUND] is True
        with lock:  # a task container's own keys: its step
            steps = {json.loads(m.local_data).get("step") for m in statuses
                     if m.path.startswith("PLAN/STEP_") and m.path.count("/") == 1 and m.local_data}
        assert steps & {1, 2}
    finally:
        STOP_WORK.set()
        plan.machine.request_preempt()
        runner.join(WAIT_S)
        server.stop()
        node.destroy_subscription(sub)
    assert not runner.is_alive()
    assert plan.userdata[PlanKey.PERSON] == "anna"  # and the plan machine keeps it


def test_the_next_task_reads_the_person_found(rig: Rig) -> None:
    """A handover to "the person" goes to whom the find of the task before put in userdata."""
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.world.taken("coke", 2.0)
    rig.fake.script["find_people"] = [anna_seen()]
    tasks = TaskList([Task(action_for(Role.FIND_PERSON), ("person", "kitchen"), 1),
                      Task(action_for(Role.HAND_OVER), ("coke",), 2)])
    plan = PlanCompiler(rig.ctx).compile(tasks)
    assert plan.execute(None) == "succeeded", plan.outcomes()
    assert rig.fake.goals["release"][0].person == "anna"


def test_a_follow_looks_for_the_person_found_before_not_another_one_in_the_room(rig: Rig) -> None:
    """"Look for a person pointing to the right in the kitchen and follow them": Anna is in the
    kitchen too; the follow's search is for Michael (whom the first found), and follows him."""
    rig.world.set_robot_pose(Pose2D(1.4, 5.4, 0.0), 1.0)

    def seen(*who: tuple[str, str]) -> Any:
        return succeed(detections=[Detection(name=n, kind="person", x=3.6 + i, y=5.0, room="kitchen", gesture=g,
                                             face_visible=True, confidence=1.0) for i, (n, g) in enumerate(who)])
    rig.fake.script["find_people"] = [seen(("michael", "pointing right")),
                                      seen(("michael", "pointing right"), ("anna", ""))]
    tasks = TaskList([Task(action_for(Role.FIND_PERSON), ("man", "kitchen", "pointing_right"), 1),
                      Task("follow_person", ("man", "bedroom"), 2)])
    plan = PlanCompiler(rig.ctx).compile(tasks)
    assert plan.execute(None) == "succeeded", plan.outcomes()
    assert [g.name for g in rig.fake.goals["find_people"]] == ["", "michael"]
    assert rig.fake.goals["follow_person"][0].person == "michael"
    assert plan.userdata[PlanKey.PERSON] == "michael"


def test_a_person_with_their_back_to_the_robot_is_faced_and_learnt_from_their_other_side(rig: Rig) -> None:
    """"Tell me the name of the person at the cupboard": she stands beside the robot with her
    back to it. The robot turns to her (it stood close enough, facing the cupboard), asks her
    name, sees no face, goes round to her far side facing her, and learns her face there."""
    def turn(a: float, b: float) -> float:
        return abs(math.remainder(a - b, math.tau))
    rig.world.set_robot_pose(Pose2D(8.5, 5.4, 1.5708), 1.0)
    rig.world.remember_command_position(1.0)
    rig.fake.script["navigate"] = [succeed(x=0.8, y=6.9, yaw=1.5708, room="kitchen"),
                                   succeed(x=0.82, y=6.9, yaw=-0.31, room="kitchen"),
                                   succeed(x=2.7, y=6.3, yaw=2.83, room="kitchen"),
                                   succeed(x=8.5, y=5.4, yaw=1.5708, room="living_room")]
    rig.fake.script["find_people"] = [succeed(detections=[Detection(
        name="", kind="person", x=1.58, y=6.65, room="kitchen", face_visible=False, confidence=0.5)])]
    rig.fake.script["listen"] = [succeed(text="my name is charlotte", speaker="charlotte")]
    rig.fake.script["learn_person"] = [abort("NOT_FOUND", "I see no face"), succeed(person=Detection(
        name="charlotte", kind="person", x=1.58, y=6.65, room="kitchen", face_visible=True, confidence=1.0))]
    tasks = TaskList([Task("tell_person_info", ("name", "cupboard"), 1)])
    plan = PlanCompiler(rig.ctx).compile(tasks)
    assert plan.execute(rig.world.robot.command_pose) == "succeeded", plan.outcomes()
    goals = rig.fake.goals["navigate"]
    assert [g.place for g in goals] == ["cupboard", "", "", ""]
    # to the person: not skipped for standing near her while facing the cupboard
    assert goals[1].use_yaw and turn(math.atan2(6.65 - goals[1].y, 1.58 - goals[1].x), goals[1].yaw) < 0.1
    # then round her to the side away from where the robot stood, facing her
    far = goals[2]
    assert far.use_yaw and abs(math.dist((far.x, far.y), (1.58, 6.65)) - 1.2) < 0.01
    assert math.dist((far.x, far.y), (0.82, 6.9)) > 2.0
    assert turn(math.atan2(6.65 - far.y, 1.58 - far.x), far.yaw) < 0.01
    assert len(rig.fake.goals["learn_person"]) == 2
    assert "Charlotte" in rig.fake.goals["say"][-1].text


def test_a_failed_search_leaves_nobody_found_for_the_next_task(rig: Rig) -> None:
    """"Find Anna, find the waving person, and follow him": when the second search finds
    nobody, "him" is not Anna: the follow is skipped, not made to follow the wrong person."""
    from tests.states.conftest import abort
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.fake.script["find_people"] = [anna_seen()] + [abort()] * 12
    tasks = TaskList([Task(action_for(Role.FIND_PERSON), ("anna", "kitchen"), 1),
                      Task(action_for(Role.FIND_PERSON), ("man", "kitchen", "waving"), 2),
                      Task("follow_person", ("man",), 3)])
    plan = PlanCompiler(rig.ctx).compile(tasks)
    plan.execute(None)
    assert [o["outcome"] for o in plan.outcomes()] == ["succeeded", "failed", "skipped"], plan.outcomes()
    assert plan.userdata[PlanKey.PERSON_FOUND] is False
    assert "follow_person" not in rig.fake.goals


def test_every_attempt_of_a_plan_is_a_transition_event(rig: Rig) -> None:
    """What introspection and the trace get (`instrument`'s events): each attempt and each
    viewpoint change inside the search's ATTEMPTS container."""
    from gpsr_smach.introspection import TransitionEvent, instrument
    from states.attempts import CHOOSE_LABEL, RETRY_LABEL
    from tests.states.conftest import abort
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.fake.script["find_people"] = [abort(), abort(), anna_seen()]
    plan = PlanCompiler(rig.ctx).compile(TaskList([Task(action_for(Role.FIND_PERSON), ("anna", "kitchen"), 1)]))
    events: list[Any] = []
    inst = instrument(plan.machine, events.append, root_path="PLAN")
    try:
        assert plan.execute(None) == "succeeded", plan.outcomes()
    finally:
        inst.remove()
    inside = [(e.from_state, e.outcome, e.to_state) for e in events
              if isinstance(e, TransitionEvent) and e.container_path.endswith("/FIND_PERSON_ATTEMPTS")]
    assert inside == [
        ("FIND_PERSON", "aborted", RETRY_LABEL), (RETRY_LABEL, "retry", CHOOSE_LABEL),
        (CHOOSE_LABEL, "turn_head_left", "TURN_HEAD_LEFT"), ("TURN_HEAD_LEFT", "succeeded", "FIND_PERSON"),
        ("FIND_PERSON", "aborted", RETRY_LABEL), (RETRY_LABEL, "retry", CHOOSE_LABEL),
        (CHOOSE_LABEL, "turn_head_right", "TURN_HEAD_RIGHT"), ("TURN_HEAD_RIGHT", "succeeded", "FIND_PERSON"),
        ("FIND_PERSON", "succeeded", None)]
    assert len(rig.fake.goals["find_people"]) == 3 and len(rig.fake.goals["look"]) == 2
