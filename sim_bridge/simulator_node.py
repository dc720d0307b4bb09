"""The simulator node: the pybullet home and robot behind the same ROS 2 interface a robot offers.

Start: `simulator --ros-args -p arena:=leipzig_2016 -p profile:=ideal -p seed:=0
-p scenario:=FILE -p gui:=false -p real_time_factor:=0.0` (see the parameters below).

Offers the skill actions `/gpsr/skills/<skill>`, publishes `/clock`, `/gpsr/robot/pose`
(the believed pose), `/gpsr/camera/image` (each rendered frame), `/gpsr/speech/robot` and
`/gpsr/speech/operator` (std_msgs/String whose data is JSON: `{"stamp": <sim seconds>,
"speaker": ..., "text": ...}`), and the test services `/gpsr/sim/ground_truth` and
`/gpsr/sim/stage`.
"""

from __future__ import annotations

import faulthandler
import json
import math
import signal
import sys
import threading
import time
import traceback
from typing import Any

import rclpy
import yaml
from builtin_interfaces.msg import Time
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image
from std_msgs.msg import String

from gpsr_interfaces.msg import EntityState, RobotPose  # type: ignore[attr-defined]
from gpsr_interfaces.srv import GetGroundTruth, Stage  # type: ignore[attr-defined]
from sim_bridge.faults import FaultError
from sim_bridge.operator import Utterance
from sim_bridge.perception import Frame
from sim_bridge.person_staging import parse_item
from sim_bridge.scenario import Scenario, ScenarioError, Staging, load_scenario, resolve_arena_path
from sim_bridge.simulation import Simulation
from sim_bridge.skills.servers import make_servers
from sim_bridge.topics import OPERATOR_SPEECH_TOPIC, ROBOT_SPEECH_TOPIC, speech_qos
from sim_bridge.truth import robot_holding
from world_model import yamlfile
from world_model.arena import DEFAULT_ARENA, ArenaError, load_arena

CLOCK_PERIOD = 0.005  # wall seconds between /clock messages
POSE_EVERY = 10  # /gpsr/robot/pose every this many clock messages


def stamp(t: float) -> Time:
    sec = int(math.floor(t))
    return Time(sec=sec, nanosec=int((t - sec) * 1e9))


class SimulatorNode(Node):
    """Builds the simulation from parameters and serves it over ROS 2."""

    def __init__(self) -> None:
        super().__init__("simulator")
        self.declare_parameter("arena", "")
        self.declare_parameter("profile", "")
        self.declare_parameter("seed", -1)
        self.declare_parameter("scenario", "")
        self.declare_parameter("gui", False)
        self.declare_parameter("real_time_factor", 0.0)
        self.declare_parameter("idle_factor", 1.0)
        self.declare_parameter("physics_hz", 240.0)
        p = {n: self.get_parameter(n).value for n in
             ("arena", "profile", "seed", "scenario", "gui", "real_time_factor", "idle_factor", "physics_hz")}
        scenario: Scenario | None = load_scenario(p["scenario"]) if p["scenario"] else None
        arena_name = p["arena"] or (resolve_arena_path(scenario) if scenario else DEFAULT_ARENA)
        arena = load_arena(arena_name)
        if scenario is not None:
            from sim_bridge.scenario import check_names
            check_names(scenario, arena)
        profile = p["profile"] or (scenario.profile if scenario and scenario.profile else "ideal")
        seed = int(p["seed"]) if int(p["seed"]) >= 0 else (scenario.seed if scenario and scenario.seed is not None
                                                             else 0)
        self.sim = Simulation(arena, profile=profile, seed=seed, physics_hz=float(p["physics_hz"]),
                              real_time_factor=float(p["real_time_factor"]), idle_factor=float(p["idle_factor"]),
                              gui=bool(p["gui"]))
        if scenario is not None:
            problems = self.sim.stage(scenario.staging, faults=scenario.faults,
                                      scripts={"operator": scenario.operator, "people": scenario.people})
            for problem in problems:
                self.get_logger().warning(f"scenario {scenario.source}: {problem}")
        self.clock_pub = self.create_publisher(Clock, "/clock", 10)
        self.pose_pub = self.create_publisher(RobotPose, "/gpsr/robot/pose", 10)
        self.image_pub = self.create_publisher(Image, "/gpsr/camera/image", 2)
        self.robot_speech_pub = self.create_publisher(String, ROBOT_SPEECH_TOPIC, speech_qos())
        self.operator_speech_pub = self.create_publisher(String, OPERATOR_SPEECH_TOPIC, speech_qos())
        self.sim.on_speech.append(self._publish_speech)
        self.sim.on_frame.append(self._publish_frame)
        group = ReentrantCallbackGroup()
        self.create_service(GetGroundTruth, "/gpsr/sim/ground_truth", self._ground_truth, callback_group=group)
        self.create_service(Stage, "/gpsr/sim/stage", self._stage, callback_group=group)
        self.servers = make_servers(self, self.sim)
        self._publishing = True
        self._pub_thread = threading.Thread(target=self._publish_loop, name="clock", daemon=True)
        self.sim.start()
        self._pub_thread.start()
        self.get_logger().info(f"simulator ready: arena {arena.name}, profile {profile}, seed {seed}"
                               + (f", scenario {scenario.name}" if scenario else ""))

    # ------------------------------------------------------------------ topics
    def _publish_loop(self) -> None:
        n = 0
        while self._publishing:
            t = self.sim.now
            try:
                self.clock_pub.publish(Clock(clock=stamp(t)))
                if n % POSE_EVERY == 0:
                    b = self.sim.believed_pose()
                    self.pose_pub.publish(RobotPose(stamp=stamp(t), x=b.x, y=b.y, yaw=b.yaw,
                                                    room=self.sim.room_at(b.point)))
            except Exception:  # the context is shutting down
                break
            n += 1
            time.sleep(CLOCK_PERIOD)

    def _publish_speech(self, u: Utterance) -> None:
        msg = String(data=json.dumps({"stamp": round(u.t, 3), "speaker": u.speaker, "text": u.text}))
        (self.robot_speech_pub if u.speaker == "robot" else self.operator_speech_pub).publish(msg)

    def _publish_frame(self, frame: Frame) -> None:
        h, w, _ = frame.rgb.shape
        msg = Image(height=h, width=w, encoding="rgb8", is_bigendian=0, step=w * 3)
        msg.header.stamp = stamp(self.sim.now)
        msg.header.frame_id = "head_camera"
        msg.data = frame.rgb.tobytes()
        self.image_pub.publish(msg)

    # ------------------------------------------------------------------ services
    def _ground_truth(self, request: Any, response: Any) -> Any:
        wanted = set(request.names)
        for e in self.sim.ground_truth():
            if wanted and e["name"] not in wanted:
                continue
            fields = EntityState.get_fields_and_field_types()  # truth may say more than the message holds
            response.entities.append(EntityState(**{k: v for k, v in e.items() if k in fields}))
        with self.sim.lock:
            response.robot_holding = robot_holding(self.sim.robot)
        response.sim_time = self.sim.now
        return response

    def _stage(self, request: Any, response: Any) -> Any:
        try:
            staging = Staging(reset=request.reset,
                              objects=_pairs(request.objects),
                              people={n: e for n, e in (parse_item(i) for i in request.people)},
                              robot=request.robot_place)
            faults = yamlfile.safe_load(request.faults_yaml) if request.faults_yaml.strip() else None
            scripts = yamlfile.safe_load(request.scripts_yaml) if request.scripts_yaml.strip() else None
            if scripts is not None:
                from sim_bridge.scenario import parse_scripts
                parse_scripts(scripts, "scripts_yaml")  # validate before changing anything
            if faults is not None:
                from sim_bridge.faults import Faults
                Faults().apply(faults)
            problems = self.sim.stage(staging, faults=faults, clear_faults=request.clear_faults, scripts=scripts)
        except (ScenarioError, FaultError, yaml.YAMLError, ValueError) as exc:
            response.success, response.message = False, str(exc)
            return response
        response.success = not problems
        response.message = "; ".join(problems) if problems else "staged"
        return response

    def shutdown(self) -> None:
        self._publishing = False
        self._pub_thread.join(timeout=2.0)
        self.sim.close()


def _pairs(items: Any) -> dict[str, str]:
    out = {}
    for item in items:
        if "=" not in item:
            raise ValueError(f"expected 'name=place', got {item!r}")
        k, v = item.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def spin(executor: MultiThreadedExecutor, node: Node) -> None:
    """Spin until shutdown or Ctrl-C. rclpy's spin ends with the first exception a callback
    raises; the simulator logs it and spins on rather than stop answering every skill."""
    while True:
        try:
            executor.spin()
            return  # shut down
        except (KeyboardInterrupt, ExternalShutdownException):
            return
        except Exception:
            node.get_logger().error(f"a callback failed; the simulator spins on:\n{traceback.format_exc()}")
            time.sleep(0.05)


def main(args: list[str] | None = None) -> int:
    # `kill -USR1 <pid>` prints every thread's stack: how to see where a stuck node waits.
    faulthandler.register(signal.SIGUSR1, all_threads=True)
    rclpy.init(args=args)
    try:
        node = SimulatorNode()
    except (ArenaError, ScenarioError, FaultError) as exc:
        print(f"simulator: {exc}", file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    executor = MultiThreadedExecutor(num_threads=8)
    executor.add_node(node)
    try:
        spin(executor, node)
    finally:
        node.shutdown()
        executor.shutdown(timeout_sec=2.0)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
