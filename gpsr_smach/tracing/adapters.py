"""Plain-data summaries of the project's own objects, for the recorder.

Duck-typed on purpose: the recorder must not depend on the world model's,
interpreter's or introspection's classes, only on the fields their contracts
name (a `BeliefEvent` with `kind`, `item`, `before`, `after`, `time`; an `Item`
or `RobotState`; a `TransitionEvent` with `container_path`, `from_state`,
`outcome`, `to_state`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any


def pose_dict(pose: Any) -> dict[str, float] | None:
    """``{"x", "y", "yaw"}`` of a Pose2D-like object (or None)."""
    if pose is None:
        return None
    return {"x": float(pose.x), "y": float(pose.y), "yaw": float(getattr(pose, "yaw", 0.0))}


def belief_summary(belief: Any) -> dict[str, Any] | None:
    """What a trace keeps of one belief: an item's type, status, zone, room, holder, pose and
    evidence, or the robot's pose, room and what it holds."""
    if belief is None:
        return None
    out: dict[str, Any] = {}
    if hasattr(belief, "status"):  # an Item
        out["type"] = belief.type
        out["status"] = belief.status
        if belief.zone:
            out["zone"] = belief.zone
        if belief.room:
            out["room"] = belief.room
        possession = getattr(belief, "possession", None)
        if possession is not None:
            out["holder"] = possession.holder
            out["possession"] = possession.kind
        provenance = getattr(belief, "provenance", None)
        if provenance is not None:
            out["source"] = provenance.source
            if provenance.by:
                out["by"] = provenance.by
        if getattr(belief, "doubt", None):
            out["doubt"] = belief.doubt
    else:  # the robot's own state
        out["type"] = "robot"
        if getattr(belief, "room", None):
            out["room"] = belief.room
        out["holding"] = list(getattr(belief, "holding", ()))
        hands = getattr(belief, "hands", None)
        if hands:
            out["hands"] = {str(hand): obj for hand, obj in hands.items()}
    pose = pose_dict(getattr(belief, "pose", None))
    if pose is not None:
        out["pose"] = pose
    return out


def container_path_text(path: Any) -> str:
    """A container path given as text or as a sequence of labels, as ``A/B/C``."""
    if isinstance(path, str):
        return path
    if isinstance(path, Sequence):
        return "/".join(str(p) for p in path)
    return str(path)


def token_words(tokens: Sequence[Any]) -> list[Any]:
    """Tokens as plain data: dicts stay, objects with `to_dict()` become dicts, others text."""
    out: list[Any] = []
    for token in tokens:
        if isinstance(token, dict | str):
            out.append(token)
        elif callable(getattr(token, "to_dict", None)):
            out.append(token.to_dict())
        else:
            out.append(str(token))
    return out
