"""The arena: the fixed description of the home the robot works in, loaded from a YAML file.

An arena file names the rooms (outlines, doors), the furniture (placements
objects stand on, beacons the robot goes to), the objects and their
categories, the people, the robot's start and waiting poses, aliases for any
name, the questions people may ask and facts about the robot. It is the
vocabulary of the interpreter, the scene of the simulator and the priors of
the world model; this package is the contract all three read
(`docs/arena-api.md`), and `ARENA_FORMAT.md` describes the file.

`load_arena` validates everything it reads and reports every problem it finds
as one `ArenaError` whose lines name the file, the entry and the field.

The parts: `model` (the dataclasses, importing neither of the others),
`validate` (the cross-checks on a model, and `ArenaError`), `convert` (YAML
values to typed values) and `loader` (files and YAML to a validated model).
This module only re-exports their public names (each part's `__all__`), so
`from world_model.arena import X` reads the same as before the split; the parts
import each other, never this module.
"""

# The parts' public names are their `__all__`s, so a name added to a part is exported here too.
from world_model.arena import loader, model, validate
from world_model.arena.loader import *  # noqa: F403
from world_model.arena.model import *  # noqa: F403
from world_model.arena.validate import *  # noqa: F403

__all__ = [*model.__all__, *validate.__all__, *loader.__all__]
