"""The parts the simulation is composed of, each used on its own: the clock without physics,
the localisation belief without a robot, the conversation without a scene, places on the
arena alone; and the simulation's old attributes forwarded to the part that owns them."""

from __future__ import annotations

import math
import re
from types import SimpleNamespace

import pytest

from sim_bridge.clock import SimClock
from sim_bridge.conversation import Conversation
from sim_bridge.faults import Drift
from sim_bridge.localisation import Localisation
from sim_bridge.operator import OPERATOR, Rule, Script
from sim_bridge.places import place_pose, resolve_place
from sim_bridge.simulation import Simulation
from sim_bridge.skill_io import SkillContext
from world_model.arena import Arena, Pose2D, load_arena


@pytest.fixture(scope="module")
def arena() -> Arena:
    return load_arena("leipzig_2016")


def test_clock_steps_its_owner_and_bounds_every_wait() -> None:
    ticks: list[float] = []
    clock = SimClock(0.01, lambda: ticks.append(clock.now))
    clock.step(0.5)
    assert len(ticks) == 50 and clock.now == pytest.approx(0.5)
    # without a sim thread the waiter steps the clock itself
    assert clock.wait_until(lambda: clock.now >= 1.0, 5.0, SkillContext()) == "ok"
    assert clock.now == pytest.approx(1.0, abs=0.1)
    assert clock.wait_until(lambda: False, 0.2, SkillContext()) == "timeout"
    assert clock.wait_until(lambda: False, 5.0, SkillContext(cancelled=lambda: True)) == "cancelled"
    clock.close()
    before = clock.now
    assert clock.wait_until(lambda: False, 5.0, SkillContext()) == "wall_timeout"
    assert clock.now == before


def test_clock_thread_runs_time_on_while_someone_waits() -> None:
    clock = SimClock(0.01, lambda: None, idle_factor=0.0)
    clock.start()
    try:
        assert clock.sleep(2.0, SkillContext(wall_cap=30.0)) == "timeout"
        assert clock.now >= 2.0
    finally:
        clock.stop()


def test_localisation_drifts_once_in_the_faults_room(arena: Arena) -> None:
    belief = Localisation()
    kitchen = arena.rooms["kitchen"].stand_pose.point
    bedroom = arena.rooms["bedroom"].stand_pose.point
    drift = Drift(in_room="kitchen", offset=(0.5, -0.25))
    belief.update(drift, arena, bedroom)
    assert not belief.drift_active and belief.believed_pose((1.0, 2.0, 0.3)) == Pose2D(1.0, 2.0, 0.3)
    belief.update(drift, arena, kitchen)
    assert belief.drift_active and belief.believed_pose((1.0, 2.0, 0.3)) == Pose2D(1.5, 1.75, 0.3)
    belief.clear()
    belief.update(Drift(believes_room="bedroom"), arena, kitchen)
    assert belief.believed_pose((*kitchen, 0.0)) == Pose2D(*bedroom, 0.0)


def test_conversation_nearest_listener_replies_after_the_robot() -> None:
    talk = Conversation()
    heard: list[str] = []
    talk.on_speech.append(lambda u: heard.append(f"{u.speaker}: {u.text}"))
    rule = [Rule(re.compile("hello"), "hello robot")]
    talk.scripts = {OPERATOR: Script(OPERATOR, rules=list(rule), use_defaults=False),
                    "anna": Script("anna", rules=list(rule), use_defaults=False, reply_delay=0.5)}
    people = {OPERATOR: SimpleNamespace(pose=Pose2D(5.0, 0.0), present=lambda now: True),
              "anna": SimpleNamespace(pose=Pose2D(1.0, 0.0), present=lambda now: True)}
    talk.robot_says("hello there", now=10.0, end_time=11.0, robot_at=(0.0, 0.0), people=people)  # type: ignore[arg-type]
    assert talk.pending_speech == [(11.5, "anna", "hello robot")]
    talk.say_due(11.4)
    assert heard == ["robot: hello there"]
    talk.say_due(11.5)
    assert heard[-1] == "anna: hello robot"
    assert talk.next_heard(since=0.0) is talk.speech[-1]
    talk.queue(20.0, OPERATOR, "later")
    talk.forget()
    assert not talk.pending_speech and talk.next_heard(since=0.0) is None


def test_conversation_the_listener_the_robot_faces_answers_not_the_nearest() -> None:
    # Ava and Emma 1 m apart, the robot facing Ava from a spot a little nearer Emma (beside
    # it, out of view): Ava says her name; facing neither, the nearest answers
    talk = Conversation()
    name = [Rule(re.compile("your name"), "my name is {name}")]
    talk.scripts = {who: Script(who, rules=list(name), use_defaults=False) for who in ("ava", "emma")}
    people = {"ava": SimpleNamespace(pose=Pose2D(6.0, 1.6), present=lambda now: True),
              "emma": SimpleNamespace(pose=Pose2D(6.0, 0.6), present=lambda now: True)}
    robot = (6.69, 0.99)
    facing_ava = math.atan2(1.6 - robot[1], 6.0 - robot[0])
    assert math.dist(robot, (6.0, 0.6)) < math.dist(robot, (6.0, 1.6))
    talk.robot_says("What is your name?", now=1.0, end_time=2.0, robot_at=robot, people=people,  # type: ignore[arg-type]
                    heading=facing_ava)
    assert [(who, text) for _t, who, text in talk.pending_speech] == [("ava", "my name is ava")]
    talk.pending_speech.clear()
    talk.robot_says("What is your name?", now=3.0, end_time=4.0, robot_at=robot, people=people,  # type: ignore[arg-type]
                    heading=facing_ava + math.pi)
    assert [who for _t, who, _text in talk.pending_speech] == ["emma"]
    talk.pending_speech.clear()
    # both in view, 2.5 m off: the one it looks at; one behind the other: the nearer
    far = (8.5, 1.1)
    talk.robot_says("What is your name?", now=5.0, end_time=6.0, robot_at=far, people=people,  # type: ignore[arg-type]
                    heading=math.atan2(0.6 - far[1], 6.0 - far[0]))
    assert [who for _t, who, _text in talk.pending_speech] == ["emma"]
    talk.pending_speech.clear()
    talk.robot_says("What is your name?", now=7.0, end_time=8.0, robot_at=far, people=people,  # type: ignore[arg-type]
                    heading=math.atan2(1.6 - far[1], 6.0 - far[0]))
    assert [who for _t, who, _text in talk.pending_speech] == ["ava"]
    talk.pending_speech.clear()
    talk.robot_says("What is your name?", now=9.0, end_time=10.0, robot_at=(6.0, 3.0), people=people,  # type: ignore[arg-type]
                    heading=-math.pi / 2)
    assert [who for _t, who, _text in talk.pending_speech] == ["ava"]


def test_the_operator_asks_its_question_only_when_the_robot_came_to_it(arena: Arena) -> None:
    talk = Conversation()
    talk.set_scripts({}, [OPERATOR, "anna"], arena.questions, seed=1)
    operator = talk.scripts[OPERATOR]
    assert operator.question is not None and operator.hearing_range is None  # hears commands anywhere
    far = {OPERATOR: SimpleNamespace(pose=Pose2D(6.0, 0.0), present=lambda now: True)}
    talk.robot_says("I am ready for your question.", now=1.0, end_time=2.0, robot_at=(0.0, 0.0),
                    people=far)  # type: ignore[arg-type]
    assert talk.pending_speech == []  # six metres away: not asked
    near = {OPERATOR: SimpleNamespace(pose=Pose2D(1.0, 0.0), present=lambda now: True)}
    talk.robot_says("I am ready for your question.", now=3.0, end_time=4.0, robot_at=(0.0, 0.0),
                    people=near)  # type: ignore[arg-type]
    assert [(who, text) for _t, who, text in talk.pending_speech] == [(OPERATOR, operator.question[0])]


def test_places_come_from_the_arena_alone(arena: Arena) -> None:
    assert resolve_place(arena, "garage") == (None, "NOT_FOUND")
    assert resolve_place(arena, "coke")[1] == "INVALID_GOAL"
    assert resolve_place(arena, "waiting_pose") == (arena.waiting_pose, "")
    door = next(iter(arena.doors.values()))
    pose, _ = resolve_place(arena, door.name)
    assert pose is not None and math.isnan(pose.yaw)
    assert place_pose(arena, door.name) == Pose2D(door.center[0], door.center[1], 0.0)
    assert place_pose(arena, "1.5,2") == Pose2D(1.5, 2.0, 0.0)


def test_simulation_attributes_live_in_their_parts(arena: Arena) -> None:
    sim = Simulation(arena, seed=1)
    try:
        sim.step(0.25)
        assert sim.now == sim.clock.now and sim.dt == sim.clock.dt
        sim.drift_active = True
        assert sim.localisation.drift_active
        assert sim.speech is sim.conversation.speech
        assert sim.walkers is sim.people_motion.walkers
        assert sim.lock is sim.clock.lock and sim.cond is sim.clock.cond
        sim.reset()
        assert not sim.drift_active and sim.epoch == sim.now
    finally:
        sim.close()
