"""The simulator's Stage request for a command, from the command's ground truth.

Before every command the world goes back to the arena's start and the objects
and people the command names are put where the command says they are (the
generator's staging facts), so a failure is the robot's, not a missing coke's.
"""

from __future__ import annotations

from dataclasses import dataclass

from .jobs import CommandJob


@dataclass(frozen=True)
class StagingRequest:
    """The fields of ``gpsr_interfaces/srv/Stage`` the evaluation sets."""

    reset: bool
    objects: tuple[str, ...]
    people: tuple[str, ...]


def staging_for(job: CommandJob) -> StagingRequest:
    """Reset, then ``object=placement`` and ``name=place`` entries in a stable order."""
    return StagingRequest(
        reset=True,
        objects=tuple(f"{obj}={place}" for obj, place in sorted(job.objects.items())),
        people=tuple(f"{name}={place}" for name, place in sorted(job.people.items())),
    )
