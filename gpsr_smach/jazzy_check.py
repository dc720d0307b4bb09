"""Check that every ROS 2 distribution installed in this Python is a Jazzy one.

The ROS 2 wheels on PyPI come in two spellings: ``ros-jazzy-<pkg>`` pins a
Jazzy release, while the plain ``ros-<pkg>`` names are the packages those pins
pull in — and, asked for on their own, resolve to a newer ROS (Kilted, rclpy
9.x) that breaks at import when mixed with Jazzy. So a plain ``ros-*``
distribution is Jazzy exactly when some ``ros-jazzy-*`` distribution requires
it, directly or through other plain ones, at a version the requirement admits.
Everything else named ``ros-*`` is reported.

Run as ``python -m gpsr_smach.jazzy_check``: prints the problems and exits 1,
or exits 0 silently.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Iterable
from dataclasses import dataclass, field
from importlib import metadata

from packaging.requirements import InvalidRequirement, Requirement
from packaging.utils import canonicalize_name
from packaging.version import InvalidVersion, Version

JAZZY_PREFIX = "ros-jazzy-"
# Prefixes of the other ROS 2 distributions published as wheels.
_OTHER_DISTRO = re.compile(r"^ros-(humble|iron|kilted|lyrical|rolling|galactic|foxy)-")


@dataclass(frozen=True)
class Distribution:
    """An installed distribution: its canonical name, version and requirements."""

    name: str
    version: str
    requires: tuple[str, ...] = field(default_factory=tuple)


def installed() -> list[Distribution]:
    """The distributions installed in the running interpreter."""
    found = []
    for dist in metadata.distributions():
        name = dist.metadata["Name"]
        if not name:
            continue
        found.append(
            Distribution(canonicalize_name(name), dist.version, tuple(dist.requires or ()))
        )
    return found


def _runtime_requirements(dist: Distribution) -> list[Requirement]:
    """Requirements of ``dist`` that apply here, extras included (``[fastrtps]``)."""
    result = []
    for text in dist.requires:
        try:
            req = Requirement(text)
        except InvalidRequirement:
            continue
        # An extra's requirements count: ros-jazzy-rclpy[fastrtps] pulls them in.
        if req.marker is not None and "extra" not in str(req.marker):
            if not req.marker.evaluate():
                continue
        result.append(req)
    return result


def problems(dists: Iterable[Distribution]) -> list[str]:
    """Every ``ros-*`` distribution that is not part of ROS 2 Jazzy, as sentences."""
    by_name = {d.name: d for d in dists}
    ros = {n: d for n, d in by_name.items() if n.startswith("ros-")}
    found: list[str] = []
    for name, dist in sorted(ros.items()):
        if _OTHER_DISTRO.match(name):
            found.append(f"{name} {dist.version} belongs to another ROS distribution than Jazzy")
    # Walk requirements from the Jazzy pins; remember which versions were asked for.
    reached: dict[str, list[Requirement]] = {}
    queue = [n for n in ros if n.startswith(JAZZY_PREFIX)]
    seen = set(queue)
    while queue:
        current = ros[queue.pop()]
        for req in _runtime_requirements(current):
            dep = canonicalize_name(req.name)
            if not dep.startswith("ros-") or dep not in ros:
                continue
            reached.setdefault(dep, []).append(req)
            if dep not in seen:
                seen.add(dep)
                queue.append(dep)
    for name, dist in sorted(ros.items()):
        if name.startswith(JAZZY_PREFIX) or _OTHER_DISTRO.match(name):
            continue
        if name not in reached:
            found.append(
                f"{name} {dist.version} is not required by any ros-jazzy-* package, "
                "so it may be from another ROS distribution (install ROS only as ros-jazzy-*)"
            )
            continue
        try:
            version = Version(dist.version)
        except InvalidVersion:
            found.append(f"{name} has an unreadable version {dist.version!r}")
            continue
        for req in reached[name]:
            if req.specifier and not req.specifier.contains(version, prereleases=True):
                found.append(
                    f"{name} {dist.version} does not satisfy '{req}' required by Jazzy packages"
                )
    return found


def main() -> int:
    """Print the problems of this interpreter's ROS install; 1 if any."""
    found = problems(installed())
    for line in found:
        print(f"ROS distribution check: {line}", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
