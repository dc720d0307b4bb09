"""Random homes: arena files drawn from a seed, for execution in arenas the robot has never seen.

``python -m world_model.generate --seed N [--rooms K] [--out FILE]`` writes one (standard
output without ``--out``); ``generate(seed, rooms)`` returns its text and the loaded arena.
The same seed gives the same file, byte for byte.

Modules: ``rooms`` (the floor plan: rooms, doors, entrance), ``furniture`` (pieces along the
walls and free-standing, stand poses), ``population`` (waiting pose, operator, objects,
categories, people, aliases, from a shipped arena's words), ``emit`` (the YAML text),
``reach`` (the reachability check), ``build`` (draw, check, draw again).
"""

from world_model.generate.build import (
           MAX_DRAWS,
           GeneratedArena,
           GenerationError,
           arena_name,
           generate,
)
from world_model.generate.rooms import MAX_ROOMS, MIN_ROOMS

__all__ = ["MAX_DRAWS", "MAX_ROOMS", "MIN_ROOMS", "GeneratedArena", "GenerationError", "arena_name",
           "generate"]
