"""The behaviours that make plans go on (thesis 4.2.2), each one switchable.

The evaluation compares runs with and without them, so every one is a flag here and a ROS
parameter of the executor node; ``recovery=False`` switches them all off at once.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any

from world_model.skills import DEFAULT_ATTEMPTS


@dataclass(frozen=True)
class Behaviours:
    """- skip_navigation: do not drive where the robot believes it already is;
    - ask_for: ask where an object is when the beliefs do not say (say, listen, update);
    - viewpoints: perception retries from other viewpoints (head turn, lateral step, the
      other side of the furniture) instead of from the same spot;
    - retries: use the attempt budget (``attempts``; off means one attempt per skill call);
    - announce_failures: say why a task failed;
    - go_on: after a failed task go on with the next one (off: the plan stops);
    - preconditions: skip (with an announcement) a task whose precondition does not hold;
    - attempts: the budget of attempts of every skill call (the first and the retries).
    """

    skip_navigation: bool = True
    ask_for: bool = True
    viewpoints: bool = True
    retries: bool = True
    announce_failures: bool = True
    go_on: bool = True
    preconditions: bool = True
    attempts: int = DEFAULT_ATTEMPTS

    @property
    def budget(self) -> int:
        return max(1, self.attempts) if self.retries else 1

    @classmethod
    def none(cls) -> Behaviours:
        """Every recovery behaviour off (the baseline of the evaluation)."""
        return cls(False, False, False, False, False, False, False, 1)

    @classmethod
    def from_params(cls, params: dict[str, Any]) -> Behaviours:
        """From a dict of parameter values (unknown keys ignored); ``recovery: false`` first
        switches everything off, then the other keys given apply."""
        base = cls() if params.get("recovery", True) else cls.none()
        names = {f.name for f in fields(cls)}
        given = {k: v for k, v in params.items() if k in names and v is not None}
        if "attempts" in given:
            given["attempts"] = int(given["attempts"])
        return replace(base, **given)
