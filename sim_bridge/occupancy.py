"""The occupancy grids of the simulation: the static one (walls and furniture, built once),
the robot's map of it (what the robot knows), the truth (what is really on the floor), and
the contact test a driving robot runs against the truth.

Two grids because the robot plans on what it knows (closed doors, people it sees, the
obstacles it has bumped into) but collides with what is there; a blockage the map lacks is
found only by driving into it.
"""

from __future__ import annotations

import math
from collections.abc import Set

from sim_bridge.planner import MARGIN, Obstacle, OccupancyGrid, wall_direction, wall_segments
from sim_bridge.robot import BASE_RADIUS, Robot
from sim_bridge.scene import Scene
from world_model.arena import Arena
from world_model.geometry import Point

#: Robot radius the planner keeps from obstacles (the arena's robot radius).
PLAN_MARGIN = 0.03
COLLISION_SLACK = 0.07


def static_grid(arena: Arena) -> OccupancyGrid:
    """Walls and furniture over the rooms' extent (with the robot's start and waiting pose),
    every door's axis measured on the axis (`OccupancyGrid.add_doorways`). From the arena
    alone, with the walls the scene builds (`wall_segments`), so the arena checks can ask the
    very grid the simulation plans on."""
    outlines = [r.outline for r in arena.rooms.values()]
    xs = [p[0] for outline in outlines for p in outline]
    ys = [p[1] for outline in outlines for p in outline]
    extra = [arena.robot_start.point, arena.waiting_pose.point]
    xs += [p[0] for p in extra]
    ys += [p[1] for p in extra]
    grid = OccupancyGrid.empty((min(xs) - MARGIN, min(ys) - MARGIN, max(xs) + MARGIN, max(ys) + MARGIN))
    doors = list(arena.doors.values())
    grid.add_doorways([(d.center, wall_direction(outlines, d.center)) for d in doors])
    grid.add_segments(wall_segments(outlines, [(d.center, d.width) for d in doors]))
    for loc in arena.locations.values():
        grid.add_obstacle(Obstacle.box(loc.name, loc.center, loc.size, loc.yaw))
    return grid


def planning_grid(static: OccupancyGrid, scene: Scene, now: float, known_obstacles: Set[str],
                  exclude_people: tuple[str, ...] = ()) -> OccupancyGrid:
    """What the robot's map says: walls, furniture, closed doors, people it sees and the
    obstacles it has bumped into."""
    obs = scene.door_obstacles(now) + scene.person_obstacles(now, exclude_people)
    obs += [ob for name, (_, ob) in scene.obstacles.items() if name in known_obstacles and ob.polygon]
    return static.with_obstacles(obs)


def truth_grid(static: OccupancyGrid, scene: Scene, now: float,
               exclude_people: tuple[str, ...] = ()) -> OccupancyGrid:
    """What is really there: the map's doors and people, and every obstacle on the floor."""
    obs = scene.door_obstacles(now) + scene.person_obstacles(now, exclude_people)
    obs += scene.floor_obstacles()
    return static.with_obstacles(obs)


def robot_collides(grid: OccupancyGrid | None, robot: Robot, point: Point) -> bool:
    """Whether moving the robot's base to `point` runs it into something of `grid` (None: no
    check): moving away from a contact is always allowed, so a robot can back out."""
    if grid is None:
        return False
    here = robot.base_pose()
    c_new = grid.clearance(point)
    # the grid's distances are good to about a cell: count contact only clearly inside
    if c_new >= BASE_RADIUS - COLLISION_SLACK:
        return False
    return c_new < grid.clearance((here[0], here[1])) - 1e-6


def obstacles_near(scene: Scene, point: Point, radius: float) -> list[str]:
    """The obstacles on the floor whose centre is within `radius` of `point`."""
    names = []
    for name, (_, ob) in scene.obstacles.items():
        if not ob.polygon:
            continue
        cx = sum(p[0] for p in ob.polygon) / len(ob.polygon)
        cy = sum(p[1] for p in ob.polygon) / len(ob.polygon)
        if math.hypot(cx - point[0], cy - point[1]) <= radius:
            names.append(name)
    return names
