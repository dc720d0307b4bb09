"""The skill servers over ROS 2, driven by plain rclpy action clients against the simulator node
in a child process (one node for the session; each test stages the world it needs)."""

from __future__ import annotations

import time


def test_navigate_door_then_waiting_pose(sim):
    # The arena's entrance opens 2 sim seconds after the reset, which a loaded machine may
    # spend before the first goal arrives: keep it shut, then let it open soon.
    ok, msg = sim.stage(faults_yaml="door_opens_at: {entrance: 100000}")
    assert ok, msg
    r = sim.call("navigate", place="waiting_pose")
    assert not r.success and r.reason == "UNREACHABLE"
    ok, msg = sim.stage(faults_yaml="door_opens_at: {entrance: 1.0}")
    assert ok, msg
    r = sim.call("wait_for_door")
    assert r.success and r.reason == "OK"
    r = sim.call("navigate", place="waiting_pose")
    assert r.success and r.room == "living_room"
    robot = sim.entity("robot")
    assert abs(robot.x - 8.5) < 0.2 and abs(robot.y - 5.4) < 0.2


def test_unknown_places(sim):
    assert sim.call("navigate", place="garage").reason == "NOT_FOUND"
    assert sim.call("navigate", place="coke").reason == "INVALID_GOAL"
    assert sim.call("attend", location="garage").reason == "NOT_FOUND"
    assert sim.call("wait_for_door", door="garage").reason == "NOT_FOUND"


def test_fetch_and_hand_over(sim):
    ok, msg = sim.stage(robot_place="kitchen_table", objects=["coke=kitchen_table"])
    assert ok, msg
    frames = sim.frames
    r = sim.call("find_objects", names=["coke"], location="kitchen_table")
    assert r.success and any(d.name == "coke" and d.location == "kitchen_table" for d in r.detections)
    assert sim.call("attend", location="kitchen_table").success
    assert sim.call("move_arm", pose="reach", object_name="coke").success
    r = sim.call("grasp", object_name="coke")
    assert r.success and r.held_object == "coke"
    assert sim.truth().robot_holding == "coke"
    assert sim.call("navigate", place="waiting_pose").success
    assert sim.call("move_arm", pose="handover", person="operator").success
    r = sim.call("release", object_name="coke", person="operator")
    assert r.success and r.landed_on == "operator"
    assert sim.entity("coke").held_by == "operator"
    deadline = time.monotonic() + 30  # a bound: the loop ends when the condition holds
    while sim.frames == frames and time.monotonic() < deadline:
        time.sleep(0.05)
    assert sim.frames > frames


def test_arm_failures(sim):
    ok, _ = sim.stage(robot_place="corridor")
    assert ok
    assert sim.call("release", location="cabinet").reason == "NOT_HOLDING"
    assert sim.call("grasp", object_name="coke").reason == "OUT_OF_REACH"
    assert sim.call("move_arm", pose="wave").reason == "INVALID_GOAL"
    assert sim.call("move_arm", pose="home").success


def test_look_and_find_people(sim):
    ok, _ = sim.stage(robot_place="kitchen", people=["anna=kitchen"])
    assert ok
    r = sim.call("look", use_target=True, target_x=5.1, target_y=4.95, target_z=1.5)
    assert r.success
    r = sim.call("find_people", name="anna")
    assert r.success and any(d.name == "anna" and d.face_visible for d in r.detections)
    assert sim.call("find_people", name="emma").reason == "NOT_FOUND"


def test_describe_learn_and_count_over_ros(sim):
    # the results with one Detection (the person described or learnt) and with many
    ok, msg = sim.stage(robot_place="kitchen", people=["anna=kitchen;posture=sitting;clothes=red jacket;known=false"])
    assert ok, msg
    assert sim.call("look", use_target=True, target_x=5.1, target_y=4.95, target_z=1.0).success
    r = sim.call("find_people", posture="sitting")
    assert r.success and any(d.posture == "sitting" and not d.name for d in r.detections), r.message
    r = sim.call("describe_person")
    assert r.success and r.person.kind == "person" and r.person.posture == "sitting" and r.person.name == "", \
        r.message
    r = sim.call("learn_person", name="anna")
    assert r.success and r.person.name == "anna", r.message
    assert any(d.name == "anna" for d in sim.call("find_people", name="anna").detections)
    r = sim.call("count_people", room="kitchen", posture="sitting")
    assert r.success and r.count == len(r.detections) >= 1
    assert sim.call("count_objects", placement="garage").reason in ("NOT_FOUND", "INVALID_GOAL")


def test_cancel_navigation(sim):
    ok, _ = sim.stage(robot_place="bed")
    assert ok
    start = sim.entity("robot")
    handle = sim.send("navigate", place="sink")
    time.sleep(0.05)
    sim.cancel(handle)
    r = sim.result(handle)
    assert r.reason == "CANCELLED" and not r.success
    end = sim.entity("robot")
    sink = (2.2, 6.8)
    assert abs(end.x - sink[0]) + abs(end.y - sink[1]) > 0.5  # stopped on the way
    assert (start.x, start.y) != (end.x, end.y) or r.distance_travelled == 0.0


def test_cancel_listen(sim):
    handle = sim.send("listen", timeout=600.0)
    time.sleep(0.1)
    sim.cancel(handle)
    assert sim.result(handle, timeout=10).reason == "CANCELLED"


def test_operator_confirms_by_default_and_speech_topics(sim):
    ok, _ = sim.stage(robot_place="waiting_pose")
    assert ok
    before = len(sim.speech)
    r = sim.call("say", text="did you say bring me the coke? say robot yes or robot no")
    assert r.success and r.duration > 0
    r = sim.call("listen", timeout=10.0)
    assert r.success and r.text == "robot yes" and r.speaker == "operator"
    deadline = time.monotonic() + 30  # a bound: the loop ends when the condition holds
    while len(sim.speech) < before + 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    said = sim.speech[before:]
    assert [s["speaker"] for s in said[:2]] == ["robot", "operator"]
    assert said[1]["stamp"] > said[0]["stamp"]


def test_scripted_operator_and_silence(sim):
    scripts = """
operator:
  commands: [go to the kitchen]
  rules:
    - {when_robot_says: "where can i find the (?P<o>\\\\w+)", reply: "the {o} is on the desk"}
    - {when_robot_says: "did you say", silent: true}
"""
    ok, msg = sim.stage(robot_place="waiting_pose", scripts_yaml=scripts)
    assert ok, msg
    sim.call("say", text="where can i find the soup?")
    assert sim.call("listen").text == "the soup is on the desk"
    sim.call("say", text="did you say go to the kitchen?")
    assert sim.call("listen", timeout=4.0).reason == "NO_SPEECH"
    sim.call("say", text="I am ready for your command")
    assert sim.call("listen").text == "go to the kitchen"


def test_staging_and_bad_staging(sim):
    ok, msg = sim.stage(objects=["coke=desk", "soup=robot"], people=["noah=absent"])
    assert ok, msg
    assert sim.entity("coke").location == "desk"
    assert sim.truth().robot_holding == "soup"
    assert sim.entity("noah") is None
    ok, msg = sim.stage(objects=["unicorn=desk"])
    assert not ok and "unicorn" in msg
    ok, msg = sim.stage(faults_yaml="{nonsense: 1}")
    assert not ok and "nonsense" in msg


def test_targeted_faults_over_ros(sim):
    ok, msg = sim.stage(robot_place="kitchen_table", objects=["coke=kitchen_table"],
                        faults_yaml="{object_hidden: [coke]}")
    assert ok, msg
    assert sim.call("find_objects", names=["coke"], location="kitchen_table").reason == "NOT_FOUND"
    assert sim.call("navigate", x=5.4, y=6.35, yaw=-2.4, use_yaw=True).success
    assert sim.call("find_objects", names=["coke"], location="kitchen_table").success
    ok, msg = sim.stage(reset=True, clear_faults=True, robot_place="corridor",
                        faults_yaml="{path_blocked: [{at: kitchen_door, size: [0.8, 0.5, 0.8]}]}")
    assert ok, msg
    assert sim.call("navigate", place="kitchen").reason == "BLOCKED"
    assert sim.call("navigate", place="kitchen").success  # around the box it now knows
    ok, msg = sim.stage(reset=True, clear_faults=True, faults_yaml="{fail_attempts: {navigation: [1]}}",
                        robot_place="corridor")
    assert ok, msg
    assert sim.call("navigate", place="kitchen").reason == "BLOCKED"
    assert sim.call("navigate", place="kitchen").success


def test_follow_and_guide(sim):
    ok, msg = sim.stage(robot_place="corridor", people=["alexander=corridor"])
    assert ok, msg
    alexander = sim.entity("alexander")
    assert sim.call("navigate", x=alexander.x - 1.2, y=alexander.y, tolerance=0.3).success
    r = sim.call("follow_person", person="alexander", until_room="kitchen", timeout=120.0)
    assert r.success, r.message
    assert r.final_room == "kitchen"
    r = sim.call("guide_person", person="alexander", place="living_room", timeout=120.0)
    assert r.success and r.person_arrived, r.message
    assert sim.entity("alexander").room == "living_room"
    assert sim.call("follow_person", person="emma").reason == "NOT_FOUND"


def test_bad_goals_do_not_break_the_server(sim):
    assert sim.call("say").reason == "INVALID_GOAL"  # nothing to say
    assert sim.call("navigate", x=float("nan"), y=0.0).reason == "INVALID_GOAL"
    assert sim.call("look", pan=float("inf")).reason == "INVALID_GOAL"
    assert sim.call("find_objects", names=["unicorn"]).reason == "NOT_FOUND"
    assert sim.call("wait_for_door", timeout=0.5).success  # the server still answers
