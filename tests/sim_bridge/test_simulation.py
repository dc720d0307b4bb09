"""The simulation and its skills without ROS: stepped in the test's own thread."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from sim_bridge import skills
from sim_bridge.scenario import Staging, load_scenario
from sim_bridge.simulation import Simulation, SkillContext
from world_model.arena import load_arena

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"


@pytest.fixture(scope="module")
def arena():
    return load_arena("leipzig_2016")


@pytest.fixture
def sim(arena):
    s = Simulation(arena, profile="ideal", seed=1)
    yield s
    s.close()


def run(sim, skill, **kw):
    return skills.SKILLS[skill](sim, SkillContext(), **kw)


def scenario_sim(arena, name):
    sc = load_scenario(SCENARIOS / f"{name}.yaml", arena)
    s = Simulation(arena, profile=sc.profile or "ideal", seed=sc.seed or 0)
    s.stage(sc.staging, faults=sc.faults, scripts={"operator": sc.operator, "people": sc.people})
    return s


def test_door_closed_then_open(sim):
    assert run(sim, "navigate", place="waiting_pose").reason == "UNREACHABLE"
    r = run(sim, "wait_for_door")
    assert r.success and r.data["opened_at"] == pytest.approx(2.0, abs=0.2)
    r = run(sim, "navigate", place="waiting_pose")
    assert r.success and r.data["room"] == "living_room"


def test_robot_drives_in_sim_time_never_jumps(sim):
    sim.stage(Staging(robot="corridor"))
    t0 = sim.now
    r = run(sim, "navigate", place="desk")
    assert r.success
    # 0.8 m/s at most: the time taken is at least distance / speed
    assert sim.now - t0 >= r.data["distance_travelled"] / 0.8 - 0.05
    assert math.dist(sim.robot.base_pose()[:2], sim.arena.locations["desk"].stand_pose.point) < 0.2


def test_unknown_and_wrong_kind_places(sim):
    assert run(sim, "navigate", place="garage").reason == "NOT_FOUND"
    assert run(sim, "navigate", place="coke").reason == "INVALID_GOAL"
    assert run(sim, "navigate", x=50.0, y=50.0).reason == "UNREACHABLE"


def test_fetch_and_place(sim):
    sim.stage(Staging(robot="kitchen_table", objects={"coke": "kitchen_table"}))
    assert run(sim, "find_objects", names=["coke"], location="kitchen_table").success
    assert run(sim, "release", location="kitchen_table").reason == "NOT_HOLDING"
    assert run(sim, "grasp", object_name="coke").data["held_object"] == "coke"
    assert run(sim, "navigate", place="cabinet").success
    r = run(sim, "release", location="cabinet")
    assert r.success and r.data["landed_on"] == "cabinet"
    assert sim.scene.location_of("coke") == "cabinet"


def test_out_of_reach_from_afar(sim):
    sim.stage(Staging(robot="corridor"))
    assert run(sim, "grasp", object_name="coke").reason == "OUT_OF_REACH"
    assert run(sim, "attend", location="kitchen_table").reason == "OUT_OF_REACH"


def test_hidden_object_found_only_after_moving(arena):
    sim = scenario_sim(arena, "sim_hidden_coke")
    try:
        r = run(sim, "find_objects", names=["coke"], location="kitchen_table")
        assert r.reason == "NOT_FOUND"
        # a lateral move: stand at the table's side instead
        table = arena.locations["kitchen_table"]
        assert run(sim, "navigate", x=table.center[0] + 1.0, y=table.center[1] + 0.75, yaw=-2.4,
                   use_yaw=True).success
        assert run(sim, "find_objects", names=["coke"], location="kitchen_table").success
    finally:
        sim.close()


def test_blocked_path(arena):
    sim = scenario_sim(arena, "sim_blocked_kitchen_door")
    try:
        # the way into the kitchen from the corridor is through the blocked door
        r = run(sim, "navigate", place="kitchen")
        assert r.reason == "BLOCKED", r.message
        assert sim.known_obstacles  # the robot's map now has the box
        r2 = run(sim, "navigate", place="kitchen")  # re-planned around it, through the dining arch
        assert r2.success, r2.message
    finally:
        sim.close()


def test_grasp_slips_on_the_way(arena):
    sim = scenario_sim(arena, "sim_grasp_slips")
    try:
        assert run(sim, "grasp", object_name="coke").success
        run(sim, "navigate", place="cabinet")
        assert sim.robot.holding() == {}
        assert run(sim, "release", location="cabinet").reason == "NOT_HOLDING"
    finally:
        sim.close()


def test_person_arrives_later(arena):
    sim = scenario_sim(arena, "sim_person_arrives_late")
    try:
        spot = dict(use_target=True, target_x=5.1, target_y=4.95, target_z=1.5)  # where anna should be
        run(sim, "look", **spot)
        assert run(sim, "find_people", name="anna").reason == "NOT_FOUND"
        sim.step(61.0)
        run(sim, "look", **spot)
        r = run(sim, "find_people", name="anna")
        assert r.success, r.message
        assert any(d["name"] == "anna" and d["face_visible"] for d in r.data["detections"])
    finally:
        sim.close()


def test_found_person_asks_and_checks(arena):
    sim = scenario_sim(arena, "sim_person_arrives_late")
    try:
        sim.step(61.0)
        assert run(sim, "navigate", x=4.0, y=4.95, tolerance=0.5).success
        run(sim, "say", text="hello anna, what is your question?")
        r = run(sim, "listen", timeout=5.0)
        assert r.data["speaker"] == "anna" and "capital" in r.data["text"]
        run(sim, "say", text="the capital of germany is berlin")
        r = run(sim, "listen", timeout=5.0)
        assert r.data["text"].startswith("that is right")
    finally:
        sim.close()


def test_a_reply_given_while_the_robot_was_slow_to_listen_is_heard(arena):
    # the operator answers a second after the robot spoke; the robot listens only 10 s later
    # (a say whose result came back late): the reply is still heard, an older one is not
    sim = scenario_sim(arena, "sim_operator_dialogue")
    try:
        run(sim, "say", text="did you say bring the soup? say robot yes or robot no")
        sim.step(10.0)
        assert run(sim, "listen").data["text"] == "robot no"
        run(sim, "say", text="did you say bring the soup? say robot yes or robot no")
        sim.step(40.0)   # beyond the reply memory
        assert run(sim, "listen", timeout=2.0).reason == "NO_SPEECH"
    finally:
        sim.close()


def test_drift_to_the_wrong_room(arena):
    sim = scenario_sim(arena, "sim_lost_in_living_room")
    try:
        r = run(sim, "navigate", place="living_table")
        assert sim.drift_active
        assert sim.room_at(sim.robot.base_pose()[:2]) == "living_room"
        assert r.data["room"] == "corridor" and not r.success
        # planning from the wrong belief, the next drive does not get where it should
        r = run(sim, "navigate", place="kitchen")
        assert not r.success or sim.room_at(sim.robot.base_pose()[:2]) != "kitchen"
    finally:
        sim.close()


def test_operator_script(arena):
    sim = scenario_sim(arena, "sim_operator_dialogue")
    try:
        run(sim, "say", text="did you say bring the soup? say robot yes or robot no")
        assert run(sim, "listen").data["text"] == "robot no"
        run(sim, "say", text="did you say bring the soup? say robot yes or robot no")
        assert run(sim, "listen").data["text"] == "robot yes"
        run(sim, "say", text="where can i find the soup?")
        assert run(sim, "listen").data["text"] == "the soup is on the desk"
        run(sim, "say", text="could you please repeat")
        assert run(sim, "listen", timeout=3.0).reason == "NO_SPEECH"
        run(sim, "say", text="I am ready for your command")
        assert run(sim, "listen").data["text"] == "bring me the soup from the desk"
        run(sim, "say", text="I am ready for your command")
        assert run(sim, "listen", timeout=3.0).reason == "NO_SPEECH"  # no command left
    finally:
        sim.close()


def outcomes(arena, seed):
    s = Simulation(arena, profile="thesis_real", seed=seed)
    try:
        s.stage(Staging(robot="kitchen_table", objects={"coke": "kitchen_table"}))
        out = []
        for _ in range(4):
            out.append(run(s, "find_objects", names=["coke"], location="kitchen_table").reason)
            r = run(s, "grasp", object_name="coke")
            out.append(r.reason)
            if r.success:
                out.append(run(s, "release", location="kitchen_table").reason)
        return out
    finally:
        s.close()


def test_same_seed_same_outcomes(arena):
    a, b = outcomes(arena, 11), outcomes(arena, 11)
    assert a == b
    assert any(outcomes(arena, s) != a for s in (12, 13, 14))


def test_every_scenario_loads(arena):
    files = sorted(SCENARIOS.glob("sim_*.yaml"))
    assert len(files) >= 8
    for f in files:
        load_scenario(f, arena)


def test_hidden_object_shows_after_a_lateral_step_not_a_small_one(arena):
    """The occluder and the executor's lateral step (0.4 m) agree: a small shift does not
    reveal the object, the lateral step does, either way."""
    sim = scenario_sim(arena, "sim_hidden_coke")
    try:
        stand = arena.locations["kitchen_table"].stand_pose
        side = stand.yaw + math.pi / 2
        for step, seen in ((0.0, False), (0.15, False), (-0.15, False), (0.4, True), (-0.4, True)):
            x, y = stand.x + step * math.cos(side), stand.y + step * math.sin(side)
            assert run(sim, "navigate", x=x, y=y, yaw=stand.yaw, use_yaw=True).success
            r = run(sim, "find_objects", names=["coke"], location="kitchen_table")
            assert r.success is seen, (step, r.message)
    finally:
        sim.close()


def test_robot_does_not_see_its_own_head(sim):
    """Tilted down at a table, the camera's view is not cut by the robot's own head."""
    sim.stage(Staging(robot="kitchen_table", objects={"coke": "kitchen_table"}))
    assert run(sim, "attend", location="kitchen_table").success
    assert run(sim, "find_objects", names=["coke"], location="kitchen_table").success
    from sim_bridge import perception
    counts = perception.pixel_counts(sim.render().mask)
    assert not [k for k in counts if k[0] == sim.robot.body]


def test_person_walks_in_after_the_looks(arena):
    sim = Simulation(arena, profile="ideal", seed=5)
    try:
        sim.stage(Staging(robot="kitchen", people={"anna": "kitchen"}),
                  faults={"person_absent_until": {"anna": {"looks": 2, "enters_from": "dining_arch"}}})
        spot = sim.scene.people["anna"].pose
        # a look from another room does not count
        sim.stage(Staging(reset=False, robot="corridor"))
        run(sim, "find_people", room="corridor")
        assert sim.looks_left == {"anna": 2}
        sim.stage(Staging(reset=False, robot="kitchen"))
        assert run(sim, "find_people", name="anna").reason == "NOT_FOUND"
        assert not sim.scene.people["anna"].present(sim.now)
        sim.step(30.0)  # time alone does not bring her
        assert not sim.scene.people["anna"].present(sim.now)
        assert run(sim, "find_people", name="anna").reason == "NOT_FOUND"
        anna = sim.scene.people["anna"]
        assert anna.present(sim.now)
        assert sim.room_at(anna.pose.point) == "kitchen"
        assert math.dist(anna.pose.point, arena.doors["dining_arch"].center) < 0.8  # just inside the arch
        sim.step(15.0)
        assert math.dist(anna.pose.point, spot.point) < 0.15 and anna.pose.yaw == pytest.approx(spot.yaw)
    finally:
        sim.close()


def test_person_looks_fault_is_checked():
    from sim_bridge.faults import FaultError, Faults
    f = Faults()
    f.apply({"person_absent_until": {"anna": {"looks": 3}, "noah": 4.0}})
    assert f.person_absent_looks == {"anna": 3} and f.person_absent_until == {"noah": 4.0}
    for bad in ({"anna": {"looks": -1}}, {"anna": {"looks": "x"}}, {"anna": {"time": 3}}, {"anna": {}}):
        with pytest.raises(FaultError, match="person_absent_until.anna"):
            Faults().apply({"person_absent_until": bad})


def test_follow_out_of_a_tight_spot_reaches_the_room(arena):
    """Anna's spot in the kitchen lies between the kitchen table and the wall: she still walks
    out of it when followed, and a follow ends where she really went."""
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="kitchen", people={"anna": "kitchen"}))
        anna = sim.scene.people["anna"]
        assert run(sim, "navigate", x=anna.pose.x - 1.0, y=anna.pose.y + 0.3, tolerance=0.6).success
        r = run(sim, "follow_person", person="anna", until_room="bathroom", timeout=120.0)
        assert r.success, r.message
        assert r.data["final_room"] == "bathroom" == sim.room_at(anna.pose.point)
    finally:
        sim.close()


def test_face_recognition_fault_misses_an_unnamed_person_too(arena):
    """A face-recognition failure is a look in which no face is recognised: neither "anna"
    nor "a person" is found; the next attempt sees her again."""
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="kitchen"), faults={"fail_attempts": {"face_recognition": [1, 2]}})
        spot = dict(use_target=True, target_x=5.1, target_y=4.95, target_z=1.5)  # where anna stands
        run(sim, "look", **spot)
        assert run(sim, "find_people", room="kitchen").reason == "NOT_FOUND"
        assert run(sim, "find_people", name="anna").reason == "NOT_FOUND"
        found = run(sim, "find_people", room="kitchen")
        assert found.success, found.message
    finally:
        sim.close()


def test_detections_are_where_the_robots_map_puts_them(arena):
    """Lost in the living room (it believes it is in the corridor), the robot sees a person
    where its own, wrong, pose puts them: shifted by localisation's error."""
    sim = scenario_sim(arena, "sim_lost_in_living_room")
    try:
        run(sim, "navigate", place="living_table")
        assert sim.drift_active
        ox, oy = sim.belief_error()
        assert math.hypot(ox, oy) > 1.0
        seen = run(sim, "find_people", room="living_room")
        assert seen.data["detections"], seen.message
        truths = [(p.pose.x, p.pose.y) for p in sim.scene.people.values()]
        for d in seen.data["detections"]:  # each one is near a person's true spot (judged from
            # depth: the centre of the body's visible points), shifted
            assert any(math.hypot(d["x"] - ox - x, d["y"] - oy - y) < 0.35 for x, y in truths), (d, ox, oy)
    finally:
        sim.close()


def test_skill_failure_reasons(arena):
    """The reason codes of the failures the executor's recovery acts on, one per skill."""
    sim = Simulation(arena, profile="ideal", seed=3)
    try:
        sim.stage(Staging(), faults={"door_opens_at": {"entrance": 100}})
        door = run(sim, "wait_for_door", timeout=5)
        assert (door.success, door.reason) == (False, "TIMEOUT"), door.message
        sim.stage(Staging(robot="waiting_pose"))
        guide = run(sim, "guide_person", person="anna", place="kitchen")  # anna is not beside the robot
        assert (guide.success, guide.reason) == (False, "NOT_FOUND"), guide.message
        far = run(sim, "release", location="kitchen_table")
        assert (far.success, far.reason) == (False, "NOT_HOLDING"), far.message
        sim.stage(Staging(robot="waiting_pose", objects={"coke": "kitchen_table"}))
        reach = run(sim, "grasp", object_name="coke")  # from the waiting pose, metres away
        assert (reach.success, reach.reason) == (False, "OUT_OF_REACH"), reach.message
    finally:
        sim.close()


def test_speech_fault_garbles_or_loses_what_is_said(arena):
    sim = Simulation(arena, profile="ideal", seed=3)
    try:
        sim.stage(Staging(robot="waiting_pose"), faults={"rates": {"speech_recognition": 0.0}})
        reasons = set()
        for _ in range(4):
            sim.someone_says("operator", "bring me the coke from the kitchen table")
            heard = run(sim, "listen", timeout=5)
            reasons.add(heard.reason)
            assert heard.reason == "NO_SPEECH" or heard.data["text"] != "bring me the coke from the kitchen table"
        assert reasons <= {"OK", "NO_SPEECH"} and reasons
    finally:
        sim.close()


def test_a_round_object_put_down_stays_on_the_top() -> None:
    # generated home 4: the paprika put on the tv stand near its edge rolled off the top when
    # round objects rolled as freely as boxes (the robot attends the stand first, as plans do)
    from world_model.generate import generate

    sim = Simulation(generate(4).arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="sink", objects={"paprika": "sink"}))
        assert run(sim, "find_objects", names=["paprika"], location="sink").success
        assert run(sim, "grasp", object_name="paprika").success
        assert run(sim, "navigate", place="tv_stand").success
        assert run(sim, "attend", location="tv_stand").success
        assert run(sim, "move_arm", pose="place", location="tv_stand").success
        r = run(sim, "release", location="tv_stand")
        assert r.success and r.data["landed_on"] == "tv_stand", r.message
    finally:
        sim.close()


def test_follow_to_a_room_ends_with_the_robot_in_it_too(arena):
    """Followed from the kitchen table to the living room, Anna steps through the dining arch
    while the robot is still in the kitchen: the follow goes on until the robot is in the
    living room with her (it ended at the arch before)."""
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="waiting_pose", people={"anna": "kitchen_table"}))
        anna = sim.scene.people["anna"]
        assert run(sim, "navigate", x=anna.pose.x - 1.0, y=anna.pose.y + 0.6, tolerance=0.6).success
        r = run(sim, "follow_person", person="anna", until_room="living_room", timeout=120.0)
        assert r.success, r.message
        assert sim.room_at(anna.pose.point) == "living_room"
        assert sim.room_at(sim.robot.base_pose()[:2]) == "living_room"
    finally:
        sim.close()


def test_letting_go_with_the_arm_held_out_to_a_person_hands_it_over(arena):
    """A handover to whoever is in front (a person the robot does not know by face): the arm
    is held out to the nearest person, and letting go there puts the object in their hand,
    not on the floor. Without the arm held out, letting go still drops it."""
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="sideshelf", objects={"apple": "sideshelf"},
                          people={"angel": {"at": "kitchen", "posture": "sitting", "known": False}}))
        assert run(sim, "grasp", object_name="apple").success
        angel = sim.scene.people["angel"]
        assert run(sim, "navigate", x=angel.pose.x + 0.8, y=angel.pose.y - 0.3, tolerance=0.3).success
        assert run(sim, "move_arm", pose="handover").success
        r = run(sim, "release", object_name="apple")
        assert r.success and r.data["landed_on"] == "angel", r.message
        assert next(e for e in sim.ground_truth() if e["name"] == "apple")["held_by"] == "angel"
        sim.stage(Staging(robot="sideshelf", objects={"apple": "sideshelf"}))
        assert run(sim, "grasp", object_name="apple").success
        assert run(sim, "release", object_name="apple").data["landed_on"] == "floor"
    finally:
        sim.close()


def test_whoever_is_in_front_is_in_the_robots_room_not_behind_a_wall(arena):
    """At the bathroom shelf Emma, in the bedroom behind the wall, is nearer than James in the
    bathroom: a guide or a handover to the person in front (no name) means James."""
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="bathroom_shelf", people={"james": "bathroom_shelf", "emma": "bedroom"}))
        robot = sim.robot.base_pose()[:2]
        james, emma = sim.scene.people["james"].pose, sim.scene.people["emma"].pose
        assert math.dist(robot, emma.point) < math.dist(robot, james.point) < 1.6
        assert run(sim, "move_arm", pose="handover").success
        assert sim.robot.presented_to == "james"
        r = run(sim, "guide_person", person="", place="office", timeout=120.0)
        assert r.success, r.message
        assert sim.room_at(sim.scene.people["james"].pose.point) == "office"
        assert sim.room_at(sim.scene.people["emma"].pose.point) == "bedroom"
    finally:
        sim.close()


def test_noah_is_seen_waving_from_the_living_rooms_stand_pose(arena):
    """Noah waves in the arena's start: looked at from where the robot stands in the living
    room, his waving forearm shows (his spot once put it inside the south wall, and the
    searches of the living room saw an arm held out, never a wave)."""
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="living_room", people={"william": "absent"}))
        noah = sim.scene.people["noah"].pose
        assert run(sim, "look", use_target=True, target_x=noah.x, target_y=noah.y, target_z=1.4).success
        r = run(sim, "find_people", gesture="waving", room="living_room")
        assert r.success, r.message
        assert [d["name"] for d in r.data["detections"] if d["gesture"] == "waving"] == ["noah"]
    finally:
        sim.close()


def test_follow_to_a_room_whose_person_stops_just_inside_closes_up_into_it(arena):
    """Jacob, met in the corridor, is followed to the kitchen: he stops at its stand pose, 0.8 m
    inside the door, and the robot at its following distance would still stand in the
    corridor; it closes up behind him until it is in the kitchen too (it stopped in the
    corridor and reported the follow done before)."""
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        assert sim.stage(Staging(reset=True, robot="waiting_pose", people={"jacob": "corridor;known=false"})) == []
        jacob = sim.scene.people["jacob"]
        ahead = jacob.pose
        assert run(sim, "navigate", x=ahead.x + 0.8 * math.cos(ahead.yaw), y=ahead.y + 0.8 * math.sin(ahead.yaw),
                   tolerance=0.3).success
        r = run(sim, "follow_person", person="jacob", until_room="kitchen", timeout=120.0)
        assert r.success, r.message
        assert sim.room_at(jacob.pose.point) == "kitchen"
        assert sim.room_at(sim.robot.base_pose()[:2]) == "kitchen"
    finally:
        sim.close()


def test_the_robot_drives_with_its_head_ahead(arena):
    """A search's look to one side (in the bedroom) leaves the head turned; the next drive
    turns it ahead first, so the people search on arrival in the office looks where the robot
    faces and sees Charlotte straight ahead (it looked to its right and missed her before)."""
    from sim_bridge.robot import HEAD_PAN
    sim = Simulation(arena, profile="ideal", seed=0)
    try:
        assert sim.stage(Staging(reset=True, robot="bedroom", people={"charlotte": "office"})) == []
        assert run(sim, "look", pan=-1.6, tilt=0.15).success
        assert run(sim, "navigate", place="office").success
        assert abs(sim.robot.joint(HEAD_PAN)) < 0.05
        found = run(sim, "find_people", name="charlotte")
        assert found.success, found.message
    finally:
        sim.close()
