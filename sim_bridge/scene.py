"""The home in pybullet, built from an arena: floor, walls with door gaps, door panels,
furniture boxes, objects as simple shapes on their placements, people as posed, dressed
kinematic bodies of boxes (`sim_bridge.bodies`).

The scene owns the bodies and knows which body is which thing (`Scene.things`), where objects
stand and who holds them. It does not step physics and does not move the robot: the
`Simulation` does that under its lock. All geometry comes from the arena file, so another arena
is another home without code changes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import pybullet as pb

from sim_bridge import bodies
from sim_bridge.planner import WALL_THICKNESS, Obstacle, wall_direction, wall_segments
from world_model import placing
from world_model.arena import Arena, Location, ObjectSpec, PersonSpec, Pose2D
from world_model.attributes import Clothes, Colour, Garment, Gesture, Posture, parse_value
from world_model.camera import PERSON_BODY_RADIUS
from world_model.geometry import Point, contains

WALL_HEIGHT = 2.0
#: A person's body radius (the camera model's: whom a person hides is drawn the same).
PERSON_RADIUS = PERSON_BODY_RADIUS
#: How far a wave goes on per rendered frame (seconds of its motion; about a seventh of a wave).
FRAME_WAVE_S = 0.15
#: Seconds a door panel takes to slide open.
DOOR_OPENING_TIME = 1.0
#: Rolling (and spinning) friction of an object on a top. Round things (shape `sphere`: fruit,
#: balls) get more: a paprika or an apple is no perfect ball, and with the value of boxes and
#: cans the little push of an opening gripper rolled it off the edge of the top it was put on
#: (6 of 1000 thesis-grammar commands over ten generated homes).
ROLLING_FRICTION = 0.001
ROUND_ROLLING_FRICTION = 0.02


def quat_yaw(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def yaw_of(quat: tuple[float, ...] | list[float]) -> float:
    x, y, z, w = quat
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


@dataclass
class Thing:
    """What a body in the scene is: kind ("wall", "door", "furniture", "object", "person",
    "operator", "obstacle", "robot") and name."""

    kind: str
    name: str


@dataclass
class DoorState:
    """A door panel: closed until `opens_at` (None: no panel, always open)."""

    name: str
    body: int | None
    center: Point
    along: Point  # unit vector along the wall
    width: float
    opens_at: float | None
    opened_at: float | None = None

    def is_open(self, now: float) -> bool:
        return self.body is None or (self.opens_at is not None and now >= self.opens_at)

    def opening(self, now: float) -> float:
        """0 closed .. 1 fully open."""
        if self.body is None:
            return 1.0
        if self.opens_at is None or now < self.opens_at:
            return 0.0
        return min(1.0, (now - self.opens_at) / DOOR_OPENING_TIME)


@dataclass
class PersonState:
    """A person in the scene: where they stand, what they do, whether they are there yet.
    `posture`, `gesture` and `clothes` are the scene's truth (what the body shows), for the
    truth service and tests: perception judges the pixels (`sim_bridge.person_perception`)."""

    name: str
    body: int
    spec: PersonSpec
    pose: Pose2D
    posture: Posture
    gesture: Gesture | None
    present_from: float | None  # sim time they appear (None: present now)
    absent: bool = False
    route: tuple[Pose2D, ...] = ()
    holding: list[str] = field(default_factory=list)
    clothes: Clothes | None = None
    kind: str = "person"

    @property
    def height(self) -> float:
        return bodies.height(Posture(self.posture))

    def present(self, now: float) -> bool:
        return not self.absent and (self.present_from is None or now >= self.present_from)

    def hand_point(self) -> tuple[float, float, float]:
        return bodies.hand_point(self.pose, Posture(self.posture), _gesture(self.gesture))

    def head_point(self) -> tuple[float, float, float]:
        return bodies.head_point(self.pose, Posture(self.posture))


FAR_AWAY = (100.0, 100.0)


class Scene:
    """Bodies of the home in one pybullet client."""

    def __init__(self, client: int, arena: Arena):
        self.client = client
        self.arena = arena
        self.things: dict[int, Thing] = {}
        self.objects: dict[str, int] = {}
        self.object_specs: dict[str, ObjectSpec] = {}
        self.people: dict[str, PersonState] = {}
        self.doors: dict[str, DoorState] = {}
        self.obstacles: dict[str, tuple[int, Obstacle]] = {}
        self.held_by_person: dict[str, tuple[str, int]] = {}  # object -> (person, constraint)
        self.body_shapes = bodies.BodyShapes(client)
        #: What each person's body shows (their `PersonState` says the same unless changed).
        self.looks: dict[str, bodies.Look] = {}
        self._now = 0.0  # the sim time of the last update (whether a re-posed person is shown)
        self._frames = 0  # frames rendered: the clock of a wave
        #: Whether one of the robot's hands holds an object (set by the simulation, which owns
        #: the robot): a held object stands on no placement, even while a hand is over one.
        self.held_by_robot: Callable[[str], bool] = lambda name: False
        self.wall_segments = wall_segments(
            [r.outline for r in arena.rooms.values()], [(d.center, d.width) for d in arena.doors.values()]
        )
        self._build()

    # ------------------------------------------------------------------ building
    def _box(self, half: tuple[float, float, float], pos: tuple[float, float, float], yaw: float,
             rgba: tuple[float, float, float, float], mass: float = 0.0) -> int:
        c = self.client
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=c)
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=c)
        return pb.createMultiBody(mass, col, vis, basePosition=pos, baseOrientation=quat_yaw(yaw),
                                  physicsClientId=c)

    def _build(self) -> None:
        c = self.client
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c)
        floor = pb.createMultiBody(0, plane, physicsClientId=c)
        self.things[floor] = Thing("floor", "floor")
        for (ax, ay), (bx, by) in self.wall_segments:
            length = math.hypot(bx - ax, by - ay)
            body = self._box((length / 2 + WALL_THICKNESS / 2, WALL_THICKNESS / 2, WALL_HEIGHT / 2),
                             ((ax + bx) / 2, (ay + by) / 2, WALL_HEIGHT / 2), math.atan2(by - ay, bx - ax),
                             (0.85, 0.85, 0.8, 1.0))
            self.things[body] = Thing("wall", "wall")
        for door in self.arena.doors.values():
            along = wall_direction([r.outline for r in self.arena.rooms.values()], door.center)
            panel: int | None = None
            if door.opens_at is not None or door.is_entrance:
                panel = self._box((door.width / 2, WALL_THICKNESS / 4, WALL_HEIGHT / 2 - 0.05),
                                 (door.center[0], door.center[1], WALL_HEIGHT / 2), math.atan2(along[1], along[0]),
                                 (0.55, 0.35, 0.2, 1.0))
                self.things[panel] = Thing("door", door.name)
            self.doors[door.name] = DoorState(door.name, panel, door.center, along, door.width, door.opens_at)
        for loc in self.arena.locations.values():
            body = self._box((loc.size[0] / 2, loc.size[1] / 2, loc.height / 2),
                             (loc.center[0], loc.center[1], loc.height / 2), loc.yaw, (0.6, 0.45, 0.3, 1.0))
            self.things[body] = Thing("furniture", loc.name)
        for spec in self.arena.objects.values():
            self.object_specs[spec.name] = spec
            self.objects[spec.name] = self._make_object(spec)
            self.things[self.objects[spec.name]] = Thing("object", spec.name)
        for person in self.arena.people.values():
            self._add_person(person.name, person)
        op = self.arena.operator_pose
        operator = PersonSpec("operator", "female", self.arena.room_at(op.point) or "", op)
        self._add_person("operator", operator, kind="operator")

    def _make_object(self, spec: ObjectSpec) -> int:
        c = self.client
        sx, sy, sz = spec.size
        color = _color_for(spec.name)
        if spec.shape == "cylinder":
            col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=sx / 2, height=sz, physicsClientId=c)
            vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=sx / 2, length=sz, rgbaColor=color, physicsClientId=c)
        elif spec.shape == "sphere":
            col = pb.createCollisionShape(pb.GEOM_SPHERE, radius=max(sx, sy, sz) / 2, physicsClientId=c)
            vis = pb.createVisualShape(pb.GEOM_SPHERE, radius=max(sx, sy, sz) / 2, rgbaColor=color, physicsClientId=c)
        else:
            half = (sx / 2, sy / 2, sz / 2)
            col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=c)
            vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=color, physicsClientId=c)
        body = pb.createMultiBody(spec.mass, col, vis, basePosition=(*FAR_AWAY, -5.0), physicsClientId=c)
        # sleeping lets objects at rest cost nothing per step (pybullet keeps bodies awake by default)
        rolling = ROUND_ROLLING_FRICTION if spec.shape == "sphere" else ROLLING_FRICTION
        pb.changeDynamics(body, -1, lateralFriction=1.0, rollingFriction=rolling, spinningFriction=rolling,
                          activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=c)
        return body

    def _add_person(self, name: str, spec: PersonSpec, kind: str = "person") -> None:
        """A person of the arena; their body is built while they are in the scene (`update_people`)."""
        state = PersonState(name, -1, spec, spec.pose, Posture(spec.posture), _gesture(spec.gesture), spec.arrives_at,
                            absent=not spec.present, route=spec.route, clothes=spec.clothes, kind=kind)
        self.people[name] = state
        self.looks[name] = bodies.Look(state.posture, state.gesture, spec.clothes)
        if state.present(0.0):
            self._build_person(state, self.looks[name])

    def _build_person(self, st: PersonState, look: bodies.Look) -> None:
        """(Re)build a person's body in the look's clothes, posture and gesture, and pose it."""
        if st.body >= 0:
            self.things.pop(st.body, None)
            pb.removeBody(st.body, physicsClientId=self.client)
        garment = look.clothes.garment if look.clothes is not None else NEUTRAL_GARMENT
        st.body = bodies.build(self.body_shapes, _clothes_colour(look.clothes, st.name), garment)
        self.things[st.body] = Thing(st.kind, st.name)
        self._pose_body(st, look)

    def _pose_body(self, st: PersonState, look: bodies.Look) -> None:
        self.looks[st.name] = look
        if st.body >= 0:
            bodies.set_legs(self.client, st.body, look.posture)
            bodies.set_arms(self.client, st.body, look.gesture)
            bodies.place(self.client, st.body, st.pose, look.posture, look.gesture)

    def set_person_looks(self, name: str, posture: Posture | str | None = None, gesture: Gesture | str | None = None,
                         clothes: Clothes | None = None) -> None:
        """Re-pose or re-dress a person now: a posture, a gesture ("" or "none": arms down) or
        clothes; None keeps what they have. The body shows it (now, or when they come into the
        scene) and the person's `posture`, `gesture` and `clothes` say it. New clothes rebuild
        the body (a new body id in `things`; what they hold is handed back to the new body)."""
        look = self.looks[name]
        if posture is not None:
            value = parse_value(Posture, str(posture))
            if value is None:
                raise ValueError(f"no posture {posture!r}")
            look = replace(look, posture=value)
        if gesture is not None:
            wanted = parse_value(Gesture, str(gesture))
            if wanted is None and str(gesture).strip().lower() not in ("", "none"):
                raise ValueError(f"no gesture {gesture!r}")
            look = replace(look, gesture=wanted)
        if clothes is not None:
            look = replace(look, clothes=clothes)
        self._apply_look(name, look)

    def restore_looks(self, name: str) -> None:
        """The person back in the arena's posture, gesture and clothes (none included: a
        staging may have dressed someone the arena leaves in the neutral look)."""
        spec = self.people[name].spec
        look = bodies.Look(spec.posture, spec.gesture, spec.clothes)
        if look != self.looks[name]:
            self._apply_look(name, look)

    def _apply_look(self, name: str, look: bodies.Look) -> None:
        """Show ``look`` on the person: re-posed, or rebuilt when the clothes change."""
        st = self.people[name]
        old = self.looks[name]
        st.posture, st.gesture, st.clothes = look.posture, look.gesture, look.clothes
        if look.clothes != old.clothes and st.body >= 0:
            held = list(st.holding)
            for obj in held:
                self.release_from_person(obj)
            self._build_person(st, look)
            for obj in held:
                self.give_to_person(obj, name)
        else:
            self._pose_body(st, look)
        if not st.present(self._now):
            self.hide_person(name)

    def restart_waves(self) -> None:
        """Waves begin again (a staging reset), so a command's frames see what they saw in any
        earlier run of the same seed."""
        self._frames = 0

    def animate(self, now: float) -> None:
        """Move what moves by itself for the next frame (a waving forearm); called before
        rendering only, so physics steps never pay for it. The wave goes on by `FRAME_WAVE_S`
        of its motion per rendered frame rather than with sim time: between commands sim time
        passes with the wall clock, and a wave read off it would make a seeded run depend on
        the machine's speed."""
        self._now = now
        self._frames += 1
        for name, look in self.looks.items():
            st = self.people[name]
            if look.gesture is Gesture.WAVING and st.body >= 0:
                bodies.set_arms(self.client, st.body, Gesture.WAVING,
                                bodies.wave_angle(self._frames * FRAME_WAVE_S, _phase(name)))

    # ------------------------------------------------------------------ objects
    def object_pose(self, name: str) -> tuple[tuple[float, float, float], float]:
        pos, orn = pb.getBasePositionAndOrientation(self.objects[name], physicsClientId=self.client)
        return (pos[0], pos[1], pos[2]), yaw_of(orn)

    def object_in_scene(self, name: str) -> bool:
        return self.object_pose(name)[0][2] > -1.0

    def remove_object(self, name: str) -> None:
        """Take an object out of the scene (far below the floor, asleep)."""
        self.release_from_person(name)
        body = self.objects[name]
        idx = list(self.objects).index(name)
        pb.resetBasePositionAndOrientation(body, (FAR_AWAY[0] + idx, FAR_AWAY[1], -5.0), (0, 0, 0, 1),
                                           physicsClientId=self.client)
        pb.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        pb.changeDynamics(body, -1, mass=0.0, physicsClientId=self.client)

    def _activate(self, name: str) -> None:
        pb.changeDynamics(self.objects[name], -1, mass=self.object_specs[name].mass, physicsClientId=self.client)

    def place_object(self, name: str, placement: str, beside: tuple[str, ...] = ()) -> bool:
        """Stand an object on a placement's top at a free spot; False when there is no room."""
        loc = self.arena.locations[placement]
        spec = self.object_specs[name]
        spot = self.free_spot(loc, spec, exclude=name)
        if spot is None:
            return False
        self.release_from_person(name)
        body = self.objects[name]
        self._activate(name)
        pb.resetBasePositionAndOrientation(body, (spot[0], spot[1], loc.height + spec.size[2] / 2 + 0.002),
                                           quat_yaw(loc.yaw), physicsClientId=self.client)
        pb.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        return True

    def free_spot(self, loc: Location, spec: ObjectSpec, exclude: str = "") -> Point | None:
        """A spot on the placement's top where a referee would stand the object: clear of the
        objects already there and in sight from the stand pose (`world_model.placing`)."""
        spots = self.free_spots(loc, spec, exclude)
        return spots[0] if spots else None

    def free_spots(self, loc: Location, spec: ObjectSpec, exclude: str = "") -> list[Point]:
        """Every such spot, best first (see `free_spot`)."""
        others = []
        for n in self.objects:
            if n != exclude and self.location_of(n) == loc.name:
                (x, y, _), _ = self.object_pose(n)
                size = self.object_specs[n].size
                others.append(placing.OnTop((x, y), max(size[:2]) / 2, size[2]))
        return placing.free_spots(loc, max(spec.size[:2]) / 2, spec.size[2], others)

    def location_of(self, name: str) -> str | None:
        """The placement an object stands on (its centre above the top, within the footprint);
        None for an object in one of the robot's hands."""
        (x, y, z), _ = self.object_pose(name)
        if z < -1.0 or self.held_by_robot(name):
            return None
        for loc in self.arena.locations.values():
            if contains(loc.footprint, (x, y)) and loc.height - 0.02 <= z <= loc.height + 0.4:
                return loc.name
        return None

    def give_to_person(self, obj: str, person: str) -> None:
        """Put an object into a person's hand (a fixed constraint to the person's body)."""
        st = self.people[person]
        if st.body < 0:
            self._build_person(st, self.looks[person])
        hx, hy, hz = st.hand_point()
        body = self.objects[obj]
        self._activate(obj)
        pb.resetBasePositionAndOrientation(body, (hx, hy, hz), (0, 0, 0, 1), physicsClientId=self.client)
        base_pos, base_orn = pb.getBasePositionAndOrientation(st.body, physicsClientId=self.client)
        inv_pos, inv_orn = pb.invertTransform(base_pos, base_orn)
        local, _ = pb.multiplyTransforms(inv_pos, inv_orn, (hx, hy, hz), (0, 0, 0, 1))
        cid = pb.createConstraint(st.body, -1, body, -1, pb.JOINT_FIXED, (0, 0, 0), local, (0, 0, 0),
                                  physicsClientId=self.client)
        pb.changeConstraint(cid, maxForce=200.0, physicsClientId=self.client)
        self.held_by_person[obj] = (person, cid)
        st.holding.append(obj)

    def release_from_person(self, obj: str) -> None:
        if obj in self.held_by_person:
            person, cid = self.held_by_person.pop(obj)
            pb.removeConstraint(cid, physicsClientId=self.client)
            if obj in self.people[person].holding:
                self.people[person].holding.remove(obj)

    # ------------------------------------------------------------------ people
    def pose_person(self, name: str, pose: Pose2D) -> None:
        """Put a person on a spot (their body, if they are in the scene now)."""
        st = self.people[name]
        st.pose = pose
        if st.body < 0:
            if st.present(self._now):
                self._build_person(st, self.looks[name])
            return
        look = self.looks[name]
        bodies.place(self.client, st.body, pose, look.posture, look.gesture)

    def hide_person(self, name: str) -> None:
        """Take a person out of the scene: their body goes (an articulated body costs every
        physics step, asleep or not); one holding something is moved far away instead."""
        st = self.people[name]
        if st.body < 0:
            return
        if st.holding:
            idx = list(self.people).index(name)
            pb.resetBasePositionAndOrientation(st.body, (FAR_AWAY[0] + idx, FAR_AWAY[1] + 5, -10.0), (0, 0, 0, 1),
                                               physicsClientId=self.client)
            return
        self.things.pop(st.body, None)
        pb.removeBody(st.body, physicsClientId=self.client)
        st.body = -1

    def shown(self, name: str) -> bool:
        """Whether the person's body is in the scene (not away or far below)."""
        st = self.people[name]
        return st.body >= 0 and pb.getBasePositionAndOrientation(st.body, physicsClientId=self.client)[0][2] > -1.0

    def update_people(self, now: float) -> None:
        """Show the people who are present, hide the others."""
        self._now = now
        for name, st in self.people.items():
            shown = self.shown(name)
            if st.present(now) and not shown:
                self.pose_person(name, st.pose)
            elif not st.present(now) and shown:
                self.hide_person(name)

    def person_obstacles(self, now: float, exclude: tuple[str, ...] = ()) -> list[Obstacle]:
        return [Obstacle.disc(n, st.pose.point, PERSON_RADIUS) for n, st in self.people.items()
                if st.present(now) and n not in exclude]

    # ------------------------------------------------------------------ doors
    def update_doors(self, now: float) -> None:
        for door in self.doors.values():
            if door.body is None:
                continue
            f = door.opening(now)
            if f > 0 and door.opened_at is None:
                door.opened_at = now
            shift = f * (door.width + 0.05)
            pos = (door.center[0] + door.along[0] * shift, door.center[1] + door.along[1] * shift, WALL_HEIGHT / 2)
            # an open panel slides into the wall (and is lowered out of the way of the doorway)
            z = WALL_HEIGHT / 2 if f < 1.0 else -WALL_HEIGHT
            pb.resetBasePositionAndOrientation(door.body, (pos[0], pos[1], z),
                                               quat_yaw(math.atan2(door.along[1], door.along[0])),
                                               physicsClientId=self.client)

    def door_obstacles(self, now: float) -> list[Obstacle]:
        """Closed doors as obstacles (thin boxes filling the gap)."""
        out = []
        for door in self.doors.values():
            if not door.is_open(now):
                out.append(Obstacle.box(door.name, door.center, (door.width + 0.1, WALL_THICKNESS),
                                        math.atan2(door.along[1], door.along[0])))
        return out

    # ------------------------------------------------------------------ obstacles
    def add_obstacle_box(self, name: str, center: Point, size: tuple[float, float, float], yaw: float = 0.0) -> None:
        """A box on the floor the robot's map does not know (a blocked path)."""
        self.remove_obstacle(name)
        body = self._box((size[0] / 2, size[1] / 2, size[2] / 2), (center[0], center[1], size[2] / 2), yaw,
                         (0.2, 0.2, 0.7, 1.0))
        self.things[body] = Thing("obstacle", name)
        self.obstacles[name] = (body, Obstacle.box(name, center, (size[0], size[1]), yaw))

    def remove_obstacle(self, name: str) -> None:
        if name in self.obstacles:
            body, _ = self.obstacles.pop(name)
            self.things.pop(body, None)
            pb.removeBody(body, physicsClientId=self.client)

    def add_occluder(self, name: str, center: tuple[float, float, float], size: tuple[float, float, float],
                     yaw: float) -> None:
        """A static box standing on furniture that hides what is behind it."""
        self.remove_obstacle(name)
        body = self._box((size[0] / 2, size[1] / 2, size[2] / 2), center, yaw, (0.9, 0.9, 0.2, 1.0))
        self.things[body] = Thing("obstacle", name)
        self.obstacles[name] = (body, Obstacle(name))

    def clear_obstacles(self) -> None:
        for name in list(self.obstacles):
            self.remove_obstacle(name)

    def floor_obstacles(self) -> list[Obstacle]:
        return [ob for _, ob in self.obstacles.values() if ob.polygon or ob.radius > 0]


def _gesture(gesture: str | None) -> Gesture | None:
    return parse_value(Gesture, gesture or "")


def _phase(name: str) -> float:
    """A stable phase per person, so people wave out of step."""
    return (sum(ord(ch) for ch in name) % 17) / 17.0 * 2.0 * math.pi


#: How each clothes colour is drawn (the garment's links: torso, sleeves, tails, collar).
CLOTHES_RGBA: dict[Colour, tuple[float, float, float, float]] = {
    Colour.BLUE: (0.15, 0.3, 0.8, 1.0), Colour.YELLOW: (0.95, 0.85, 0.15, 1.0), Colour.BLACK: (0.08, 0.08, 0.08, 1.0),
    Colour.WHITE: (0.95, 0.95, 0.95, 1.0), Colour.RED: (0.85, 0.12, 0.1, 1.0), Colour.ORANGE: (0.95, 0.5, 0.1, 1.0),
    Colour.GRAY: (0.5, 0.5, 0.5, 1.0),
}


#: What a person without clothes in the arena wears (in a stable colour per name).
NEUTRAL_GARMENT = Garment.T_SHIRT


def _clothes_colour(clothes: Clothes | None, name: str) -> tuple[float, float, float, float]:
    """The colour of a person's garment: their clothes' colour, else a stable colour per name."""
    return CLOTHES_RGBA[clothes.colour] if clothes is not None else _color_for("shirt" + name)


def _color_for(name: str) -> tuple[float, float, float, float]:
    """A stable colour per name (no randomness, so renders are reproducible)."""
    h = sum((i + 1) * ord(ch) for i, ch in enumerate(name))
    return (0.2 + (h % 7) / 10.0, 0.2 + (h // 7 % 7) / 10.0, 0.2 + (h // 49 % 7) / 10.0, 1.0)
