"""A small valid home for arena-format tests: two rooms side by side (west 0-4 m, east 4-8 m,
3 m deep), the entrance in the west wall, a shelf in the east room, one cup on it. Tests copy
it with some sections replaced (`home`) and read it as a file would be (`load`, `problems`)."""

from __future__ import annotations

import copy
from typing import Any

import pytest
import yaml

from world_model.arena import Arena, ArenaError, parse_arena

TWO_ROOMS: dict[str, Any] = {
    "rooms": {
        "west": {"outline": [[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]], "stand_pose": [1.0, 1.5, 0.0]},
        "east": {"outline": [[4.0, 0.0], [8.0, 0.0], [8.0, 3.0], [4.0, 3.0]], "stand_pose": [6.5, 1.5, 0.0]},
    },
    "doors": {
        "front": {"between": ["west", "outside"], "center": [0.0, 1.5], "width": 1.0, "entrance": True},
        "inner": {"between": ["west", "east"], "center": [4.0, 1.5], "width": 1.0},
    },
    "robot": {"start": [-1.0, 1.5, 0.0], "entrance_door": "front", "waiting_pose": [1.0, 2.2]},
    "operator": {"pose": [1.0, 0.6]},
    "locations": {
        "shelf": {"room": "east", "center": [7.7, 1.5], "size": [0.4, 1.0], "height": 0.8,
                  "stand_pose": [6.9, 1.5, 0.0], "placement": True},
    },
    "categories": {"things": {"default_location": "shelf"}},
    "objects": {"cup": {"category": "things", "size": [0.08, 0.08, 0.1], "start": "shelf"}},
}


def home(base: dict[str, Any] = TWO_ROOMS, **sections: Any) -> dict[str, Any]:
    """A copy of ``base`` with whole sections replaced."""
    data = copy.deepcopy(base)
    data.update(copy.deepcopy(sections))
    return data


def load(data: dict[str, Any], name: str = "home.yaml") -> Arena:
    return parse_arena(yaml.safe_dump(data), name)


def problems(data: dict[str, Any]) -> list[str]:
    """The loader's problems with ``data`` (it must refuse it)."""
    with pytest.raises(ArenaError) as info:
        load(data)
    return info.value.problems
