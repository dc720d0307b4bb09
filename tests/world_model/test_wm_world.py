"""The WorldModel: priors from the arena, every update with its provenance and event, lookups,
bad input, thread safety."""

from __future__ import annotations

import threading

import pytest

from world_model.arena import Arena, Pose2D
from world_model.beliefs import (
    ACTED,
    HELD_BY_PERSON,
    HELD_BY_ROBOT,
    NOT_FOUND,
    ON_PLACEMENT,
    PRIOR,
    SEEN,
    STATUS_EXPECTED,
    STATUS_GIVEN,
    STATUS_HELD,
    STATUS_LOST,
    STATUS_MISSING,
    STATUS_SEEN,
    STATUS_UNKNOWN,
    TOLD,
    BeliefEvent,
    Item,
    RobotState,
    item_from_dict,
    item_to_dict,
)
from world_model.world import WorldModel, WorldModelError


@pytest.fixture
def world(leipzig: Arena) -> WorldModel:
    return WorldModel(leipzig)


@pytest.fixture
def events(world: WorldModel) -> list[BeliefEvent]:
    seen: list[BeliefEvent] = []
    world.subscribe(seen.append)
    return seen


def test_priors(world: WorldModel, leipzig: Arena):
    coke = world.item("coke")
    assert coke is not None and coke.type == "object"
    assert coke.status == STATUS_EXPECTED and coke.zone == "kitchen_table" and coke.room == "kitchen"
    assert coke.provenance.source == PRIOR and coke.possession is not None
    assert coke.possession.kind == ON_PLACEMENT and coke.attributes["category"] == "drinks"
    anna = world.item("Anna")
    assert anna is not None and anna.status == STATUS_EXPECTED and anna.room == "kitchen" and anna.pose is None
    assert world.item("taylor").status == STATUS_UNKNOWN  # not present in the scene
    assert world.item("desk").type == "location" and world.item("kitchen").type == "room"
    assert world.robot.pose == leipzig.robot_start and world.robot.room is None
    assert world.location_of("coke") == "kitchen_table"
    assert world.pose_of("anna") is None  # a usual room is not a pose


def test_people_priors_off(leipzig: Arena):
    assert WorldModel(leipzig, people_priors=False).item("anna").status == STATUS_UNKNOWN


def test_seen_at(world: WorldModel, events):
    robot = Pose2D(1.2, 1.3, -1.57)
    item = world.seen_at("coke", "desk", 10.0, by_skill="find_objects", robot_pose=robot)
    assert item.status == STATUS_SEEN and item.zone == "desk" and item.room == "office"
    assert item.provenance.source == SEEN and item.provenance.time == 10.0
    assert item.provenance.by == "find_objects" and item.provenance.robot_pose == robot
    assert item.possession.kind == ON_PLACEMENT and item.possession.holder == "desk"
    assert [e.kind for e in events] == ["seen"]
    event = events[0]
    assert event.item == "coke" and event.before.zone == "kitchen_table" and event.after == item and event.time == 10.0
    assert world.pose_of("coke") == Pose2D(1.2, 0.4, 0.0)
    exact = world.seen_at("coke", "desk", 11.0, pose=Pose2D(1.0, 0.5))
    assert world.pose_of("coke") == exact.pose == Pose2D(1.0, 0.5)
    assert world.now == 11.0


def test_seen_in_a_room(world: WorldModel):
    item = world.seen_at("soup", "office", 5.0)
    assert item.zone == "office" and item.room == "office" and item.possession is None


def test_not_found_where_believed(world: WorldModel, events):
    world.seen_at("soup", "desk", 10.0)
    item = world.not_found_at("soup", "desk", 70.0, by_skill="find_objects")
    assert item.status == STATUS_MISSING and item.zone is None and not item.known
    assert item.provenance.source == NOT_FOUND and item.provenance.time == 70.0
    assert item.last_known is not None and item.last_known.zone == "desk"
    assert item.last_known.provenance.source == SEEN and item.doubt
    assert world.location_of("soup") is None and world.pose_of("soup") is None
    assert [e.kind for e in events] == ["seen", "not_found"]


def test_not_found_elsewhere_changes_nothing(world: WorldModel, events):
    before = world.item("coke")
    assert world.not_found_at("coke", "desk", 3.0) == before
    assert events == []
    assert world.last_perception is not None and world.last_perception.missing == ("coke",)


def test_not_found_in_the_room_of_the_belief(world: WorldModel):
    assert world.not_found_at("coke", "kitchen", 3.0).status == STATUS_MISSING


def test_taken_placed_handed(world: WorldModel, events):
    world.set_robot_pose(Pose2D(4.4, 6.55, -1.57), 1.0)
    taken = world.taken("coke", 2.0)
    assert taken.status == STATUS_HELD and taken.possession.kind == HELD_BY_ROBOT and taken.grasp == "gripper"
    assert taken.provenance.source == ACTED and world.robot.holding == ("coke",)
    assert world.pose_of("coke") == world.robot.pose and world.location_of("coke") is None
    placed = world.placed_on("coke", "dining_table", 3.0)
    assert placed.status == STATUS_SEEN and placed.zone == "dining_table" and world.robot.holding == ()
    world.taken("coke", 4.0)
    world.person_seen("anna", Pose2D(5.1, 4.95), 5.0)
    handed = world.handed_to("coke", "anna", 6.0)
    assert handed.status == STATUS_GIVEN and handed.possession.kind == HELD_BY_PERSON
    assert handed.possession.holder == "anna" and handed.room == "kitchen" and world.robot.holding == ()
    world.person_seen("anna", Pose2D(2.0, 4.9), 7.0)
    assert world.pose_of("coke") == Pose2D(2.0, 4.9)  # follows the person who has it
    kinds = [e.kind for e in events]
    assert kinds.count("taken") == 2 and "placed" in kinds and "handed" in kinds and "robot_holding" in kinds


def test_forget_goes_back_to_the_priors_but_keeps_the_pose(world: WorldModel, leipzig: Arena, events):
    prior = WorldModel(leipzig).snapshot()
    pose = Pose2D(4.4, 6.55, -1.57)
    world.set_robot_pose(pose, 1.0)
    world.remember_command_position(1.5)
    world.taken("coke", 2.0)
    world.person_seen("anna", Pose2D(5.1, 4.95), 3.0)
    events.clear()
    world.forget(4.0)
    assert world.robot.holding == () and world.robot.command_pose is None
    assert world.robot.pose == pose
    assert world.item("coke") == prior.items["coke"] and world.item("anna") == prior.items["anna"]
    assert world.last_perception is None
    assert {e.kind for e in events} == {"forgotten"}
    assert {e.item for e in events} == {"coke", "anna", "robot"}
    events.clear()
    world.forget(5.0)
    assert events == []  # nothing left to forget


def test_handed_to_operator(world: WorldModel):
    world.taken("soup", 1.0)
    assert world.handed_to("soup", "operator", 2.0).possession.holder == "operator"


def test_people(world: WorldModel, events):
    anna = world.person_seen("anna", Pose2D(5.1, 4.95, 3.14), 12.0, attributes={"gesture": "waving"})
    assert anna.status == STATUS_SEEN and anna.room == "kitchen" and anna.attributes["gesture"] == "waving"
    assert anna.attributes["gender"] == "female" and world.pose_of("anna") == Pose2D(5.1, 4.95, 3.14)
    stranger = world.person_seen("person_1", Pose2D(7.0, 5.0), 13.0)
    assert stranger.attributes["identified"] == "no" and stranger.room == "living_room"
    lost = world.person_lost("anna", 20.0)
    assert lost.status == STATUS_LOST and lost.last_known.room == "kitchen" and world.pose_of("anna") is None
    assert [e.kind for e in events] == ["person_seen", "person_seen", "person_lost"]
    assert world.stand_pose_of("person_1") is not None


def test_told_by_operator(world: WorldModel):
    told = world.told_by_operator("soup", "kitchen_table", 5.0)
    assert told.status == STATUS_EXPECTED and told.provenance.source == TOLD and told.doubt is None
    world.seen_at("soup", "desk", 6.0)
    contradicted = world.told_by_operator("soup", "bar", 7.0)
    assert contradicted.doubt and "desk" in contradicted.doubt
    assert world.told_by_operator("alfred", "kitchen", 8.0).room == "kitchen"


def test_robot_state_and_command_position(world: WorldModel, events):
    state = world.set_robot_pose(Pose2D(8.5, 5.4, 1.57), 30.0)
    assert state.room == "living_room" and state.time == 30.0
    world.remember_command_position(31.0)
    assert world.robot.command_pose == Pose2D(8.5, 5.4, 1.57) and world.robot.command_room == "living_room"
    assert world.pose_of("current_loc") == Pose2D(8.5, 5.4, 1.57)
    assert [e.kind for e in events] == ["robot_pose", "command_position"]
    assert isinstance(events[0].after, RobotState)
    world.set_robot_pose(Pose2D(8.5, 5.4, 1.57), 30.0)  # no change, no event
    assert len(events) == 2


def test_lookups(world: WorldModel, leipzig: Arena):
    assert world.pose_of("desk") == Pose2D(1.2, 0.4, 0.0)
    assert world.pose_of("kitchen") == leipzig.rooms["kitchen"].stand_pose
    assert world.stand_pose_of("desk") == leipzig.locations["desk"].stand_pose
    assert world.stand_pose_of("coke") == leipzig.locations["kitchen_table"].stand_pose
    assert world.pose_of("nothing at all") is None and world.item("nothing at all") is None
    assert world.pose_of("current_loc") is None
    assert len(world.items("object")) == len(leipzig.objects)


@pytest.mark.parametrize("call", [
    lambda w: w.seen_at("unicorn", "desk", 999.0),
    lambda w: w.seen_at("coke", "garage", 1.0),
    lambda w: w.seen_at("anna", "desk", 1.0),
    lambda w: w.taken("kitchen", 1.0),
    lambda w: w.placed_on("coke", "moon", 1.0),
    lambda w: w.person_seen("desk", None, 1.0),
    lambda w: w.person_seen("anna", None, 1.0, room="garage"),
    lambda w: w.person_lost("nobody_known", 1.0),
    lambda w: w.told_by_operator("unicorn", "desk", 1.0),
    lambda w: w.seen_at("coke", "desk", float("nan")),
])
def test_bad_input_changes_nothing(world: WorldModel, events, call):
    before = world.snapshot()
    with pytest.raises(WorldModelError):
        call(world)
    after = world.snapshot()
    assert after.items == before.items and events == []
    assert after.time == before.time  # the clock did not move either


def test_unsubscribe_and_broken_subscriber(world: WorldModel):
    got: list[BeliefEvent] = []
    unsubscribe = world.subscribe(got.append)

    def broken(event: BeliefEvent) -> None:
        raise RuntimeError("subscriber bug")

    world.subscribe(broken)
    world.seen_at("coke", "desk", 1.0)
    unsubscribe()
    world.seen_at("coke", "bar", 2.0)
    assert [e.after.zone for e in got] == ["desk"]
    assert world.item("coke").zone == "bar"


def test_events_are_ordered_and_complete_under_threads(world: WorldModel):
    got: list[BeliefEvent] = []
    world.subscribe(got.append)
    objects = ["coke", "soup", "pringles", "sponge", "beer", "tea"]
    places = ["desk", "bar", "sink", "cabinet"]

    def worker(k: int) -> None:
        for i in range(50):
            world.seen_at(objects[(k + i) % len(objects)], places[i % len(places)], float(i))
            world.set_robot_pose(Pose2D(1.0 + k, 1.0 + i * 0.01), float(i))

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [e.seq for e in got] == list(range(1, len(got) + 1))
    last_zone = {}
    for e in got:
        if isinstance(e.after, Item):
            last_zone[e.item] = e.after.zone
    for name, zone in last_zone.items():
        assert world.item(name).zone == zone


def test_snapshot_and_restore(world: WorldModel, leipzig: Arena):
    world.seen_at("coke", "desk", 1.0)
    world.set_robot_pose(Pose2D(1.0, 1.0), 2.0)
    snap = world.snapshot()
    other = WorldModel(leipzig)
    got: list[BeliefEvent] = []
    other.subscribe(got.append)
    other.restore(snap)
    assert other.item("coke") == world.item("coke") and other.robot == world.robot
    assert {e.kind for e in got} == {"restored"}


def test_item_codec_round_trip(world: WorldModel):
    world.seen_at("soup", "desk", 1.0, robot_pose=Pose2D(1, 2, 3))
    world.not_found_at("soup", "desk", 2.0)
    item = world.item("soup")
    assert item_from_dict(item_to_dict(item)) == item


def test_forget_and_restore_drop_what_the_target_state_lacks(world: WorldModel, events):
    from world_model.queries import how_many_people

    snap = world.snapshot()
    world.person_seen("person 7", None, 3.0, room="kitchen")  # an unidentified person, tracked
    assert how_many_people(world, "kitchen").count == 1
    world.restore(snap)
    assert world.item("person_7") is None and how_many_people(world, "kitchen").count == 0
    assert events[-1].item == "person_7" and events[-1].after is None
    world.person_seen("person 8", None, 4.0, room="kitchen")
    world.forget(5.0)
    assert world.item("person_8") is None and how_many_people(world, "kitchen").count == 0
