"""The robot's two hands (no ROS): the names the interfaces, the simulator and the executor
share, the order a grasp picks a free hand in, and the sentence said when both are full.

The thesis robot Justina has two arms; a Category I command often takes two objects ("get
the soap from the desk, pick up the tray from the tv stand, ..."), each carried in one hand.
`Hand` is a `StrEnum`, so a member equals its name in messages ("left", "right") and code
that branches on a hand names the member, never a quoted string.
"""

from __future__ import annotations

import enum
from collections.abc import Sequence


class Hand(enum.StrEnum):
    """One of the robot's hands; its value is the word the interfaces carry."""

    LEFT = "left"
    RIGHT = "right"


#: The order a grasp that names no hand picks a free one in: the right hand first.
GRASP_ORDER: tuple[Hand, ...] = (Hand.RIGHT, Hand.LEFT)


def parse_hand(word: str) -> Hand | None:
    """The hand a goal names ("left", "Right "), None for "" (any free hand); `ValueError`
    for a word that is no hand."""
    word = word.strip().lower()
    if not word:
        return None
    try:
        return Hand(word)
    except ValueError:
        known = ", ".join(h.value for h in Hand)
        raise ValueError(f"I have no hand called {word!r}; known: {known}") from None


def hands_full(held: Sequence[str]) -> str:
    """ "my hands are full: I hold the soap and the tray" (the objects as people say them)."""
    things = " and ".join(f"the {name}" for name in held)
    return f"my hands are full: I hold {things}"
