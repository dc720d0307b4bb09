"""The faces the robot knows: whom it names when a face shows.

The arena's people are known by face from the start unless the arena marks them `known:
false`; a staging can mark a person known or unknown; `learn_person` remembers the face in
view under the name the person told. The memory maps the person in the scene (whose face
it is) to the name the robot knows them by. A staging reset goes back to the arena's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from sim_bridge.operator import OPERATOR
from world_model.arena import Arena


@dataclass
class FaceMemory:
    """Person in the scene -> the name the robot recognises their face by."""

    names: dict[str, str] = field(default_factory=dict)

    def reset(self, arena: Arena) -> None:
        """Back to the arena's: every person it does not mark unknown, and the operator."""
        self.names = {name: name for name, spec in arena.people.items() if spec.known}
        self.names[OPERATOR] = OPERATOR

    def name_of(self, person: str) -> str:
        """The name the robot knows the person's face by; "" for a face it does not know."""
        return self.names.get(person, "")

    def learn(self, person: str, name: str) -> None:
        """The person's face is known as `name` from now on (nobody else's face is any more)."""
        for other, known in list(self.names.items()):
            if known == name and other != person:
                del self.names[other]
        self.names[person] = name

    def forget(self, person: str) -> None:
        self.names.pop(person, None)
