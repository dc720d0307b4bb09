"""Reading the project's YAML data with YAML 1.2 booleans.

PyYAML follows YAML 1.1, where the bare words ``on``, ``off``, ``yes``, ``no``, ``y`` and
``n`` are booleans. In arena files, grammars and templates they are words ("put it on the
desk", "robot no"), so only ``true`` and ``false`` are booleans here.
"""

from __future__ import annotations

import re
from typing import Any, TextIO

import yaml

#: libyaml's parser when PyYAML was built with it (ten times faster on an arena file), else
#: PyYAML's own; both report the line and column of a syntax error.
_Base: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_Base):  # type: ignore[valid-type, misc]
    """SafeLoader whose booleans are YAML 1.2's: true and false only."""


_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                              list("tTfF"))


def safe_load(stream: str | bytes | TextIO) -> Any:
    """``yaml.safe_load`` with YAML 1.2 booleans (see the module docstring)."""
    return yaml.load(stream, Loader=_Loader)  # noqa: S506 - a SafeLoader subclass
