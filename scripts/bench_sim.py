"""Benchmark of the simulator: real-time factor of driving across the arena (physics at its
normal 240 Hz step, no rendering while driving), wall time of one find-objects call
including rendering, and with six posed people 2-4 m in front of the robot (different
postures, gestures and garments, one waving): the real-time factor of standing there and
the wall time of one frame of people perception (render + `person_perception.judge` of every
person in it). `--json` prints {"drive_real_time_factor", "find_objects_ms",
"people_real_time_factor", "people_perception_ms", "people_judged_right"} and the two the
targets hold for, the worse of each pair: "real_time_factor" (>= 20) and "perception_ms"
(<= 100).

Runs the simulation in this process without ROS (the skills are the ones the servers run).
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sim_bridge import person_perception, skills  # noqa: E402
from sim_bridge.robot import HEAD_TILT  # noqa: E402
from sim_bridge.scenario import Staging  # noqa: E402
from sim_bridge.simulation import Simulation, SkillContext  # noqa: E402
from world_model.arena import Pose2D, load_arena  # noqa: E402
from world_model.attributes import Clothes, Colour, Garment, Gesture, Posture  # noqa: E402
from world_model.camera import PEOPLE_TILT  # noqa: E402

#: The six people: (left of the robot, ahead of it) in metres, posture, gesture, clothes.
SIX = (
    (0.6, 2.9, Posture.STANDING, Gesture.WAVING, Clothes(Colour.RED, Garment.JACKET)),
    (-1.0, 3.8, Posture.STANDING, Gesture.POINTING_LEFT, Clothes(Colour.WHITE, Garment.SHIRT)),
    (-1.5, 3.3, Posture.SITTING, Gesture.RAISING_LEFT_ARM, Clothes(Colour.BLUE, Garment.COAT)),
    (0.1, 4.0, Posture.STANDING, None, Clothes(Colour.GRAY, Garment.T_SHIRT)),
    (-0.5, 2.4, Posture.LYING, Gesture.RAISING_RIGHT_ARM, Clothes(Colour.YELLOW, Garment.SWEATER)),
    (1.1, 3.9, Posture.STANDING, Gesture.POINTING_RIGHT, Clothes(Colour.ORANGE, Garment.BLOUSE)),
)


def bench_people(sim: Simulation, frames: int) -> dict[str, float]:
    """Six posed people in front of the robot (on the open floor south of the home, the
    robot facing it): the real-time factor of standing there and one frame's perception."""
    robot = (5.0, -6.5, math.pi / 2)
    scene = sim.scene
    for st in scene.people.values():
        st.absent = True
    chosen = [n for n in scene.people if n != "operator"][:len(SIX)]
    for name, (left, ahead, posture, gesture, clothes) in zip(chosen, SIX, strict=True):
        st = scene.people[name]
        st.absent, st.present_from = False, None
        # facing the robot, a little turned
        scene.pose_person(name, Pose2D(robot[0] - left, robot[1] + ahead, -math.pi / 2 + 0.1 * left))
        scene.set_person_looks(name, posture=posture, gesture=gesture or "none", clothes=clothes)
    scene.update_people(sim.now)
    sim.robot.set_base_pose(*robot)
    sim.robot.set_joint(HEAD_TILT, PEOPLE_TILT)
    t0, w0 = sim.now, time.perf_counter()
    sim.step(10.0)
    rtf = (sim.now - t0) / (time.perf_counter() - w0)
    times, right = [], 0
    for _ in range(frames):
        sim.step(0.13)
        w0 = time.perf_counter()
        frame = sim.render()
        looks = [person_perception.judge(frame, scene.people[n].body) for n in chosen]
        times.append(time.perf_counter() - w0)
        for look, (_, _, posture, gesture, clothes) in zip(looks, SIX, strict=True):
            shown = Gesture.RAISING_RIGHT_ARM if gesture is Gesture.WAVING else gesture
            right += look is not None and (look.posture, look.gesture, look.colour, look.garment) == \
                (posture, shown, clothes.colour, clothes.garment)
    return {"people_real_time_factor": round(rtf, 1), "people_perception_ms": round(statistics.median(times) * 1000.0, 1),
            "people_judged_right": round(right / (frames * len(SIX)), 3)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object of figures")
    parser.add_argument("--arena", default="leipzig_2016")
    parser.add_argument("--trips", type=int, default=4, help="drives across the arena")
    parser.add_argument("--finds", type=int, default=20, help="find-objects calls timed")
    parser.add_argument("--frames", type=int, default=20, help="people-perception frames timed")
    args = parser.parse_args()
    sim = Simulation(load_arena(args.arena), profile="ideal", seed=0)
    ctx = SkillContext()
    try:
        sim.stage(Staging(robot="bed"))
        sim.step(3.0)  # let the objects settle and fall asleep
        sim_time = wall = distance = 0.0
        for i in range(args.trips):
            place = "cupboard" if i % 2 == 0 else "bed"
            t0, w0 = sim.now, time.perf_counter()
            r = skills.SKILLS["navigate"](sim, ctx, place=place)
            wall += time.perf_counter() - w0
            sim_time += sim.now - t0
            distance += float(r.data["distance_travelled"])
            if not r.success:
                print(f"navigation failed: {r.message}", file=sys.stderr)
                return 1
        sim.stage(Staging(robot="kitchen_table", objects={"coke": "kitchen_table"}))
        times = []
        for _ in range(args.finds):
            w0 = time.perf_counter()
            r = skills.SKILLS["find_objects"](sim, ctx, names=["coke"], location="kitchen_table")
            times.append(time.perf_counter() - w0)
        figures = {"drive_real_time_factor": round(sim_time / wall, 1),
                   "find_objects_ms": round(statistics.median(times) * 1000.0, 1)}
        figures.update(bench_people(sim, args.frames))
        # the figures the targets hold for: the worse of driving and of six posed people in view
        figures["real_time_factor"] = min(figures["drive_real_time_factor"], figures["people_real_time_factor"])
        figures["perception_ms"] = max(figures["find_objects_ms"], figures["people_perception_ms"])
        if args.json:
            print(json.dumps(figures))
        else:
            print(f"{'figure':<34}{'value':>10}  target")
            print(f"{'drive real-time factor':<34}{figures['drive_real_time_factor']:>9.1f}x  >= 20x"
                  f"   ({args.trips} trips, {distance:.1f} m, {sim_time:.1f} s sim in {wall:.2f} s wall)")
            print(f"{'find_objects wall time (median)':<34}{figures['find_objects_ms']:>8.1f}ms  <= 100 ms"
                  f"   ({args.finds} calls, 160x120 TinyRenderer)")
            print(f"{'six people real-time factor':<34}{figures['people_real_time_factor']:>9.1f}x  >= 20x"
                  "   (10 s sim standing, one waving)")
            print(f"{'people perception (median)':<34}{figures['people_perception_ms']:>8.1f}ms  <= 100 ms"
                  f"   ({args.frames} frames: render + judge of six people;"
                  f" {figures['people_judged_right']:.0%} judged right in all four)")
        return 0
    finally:
        sim.close()


if __name__ == "__main__":
    sys.exit(main())
