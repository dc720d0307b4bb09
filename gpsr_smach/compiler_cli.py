"""``python -m gpsr_smach.compiler "COMMAND" [--arena FILE] [--dot]``: interpret a command
and compile it into its plan machine, without ROS, and print the machine.

The machine is printed as the indented outline of `gpsr_smach.introspection.to_text`, or
with ``--dot`` as Graphviz DOT. A command the interpreter does not understand prints the
interpreter's reason and exits 1; an arena that cannot be read exits 2.

The plan is built on a `CompileOnlySkillContext`: the leaf states get the robot's beliefs
(the arena's priors) and the skill registry's names, but no ROS clients, so the machine can
be looked at, never run.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping
from typing import Any

from states.errors import SkillStateError, UnknownSkillError
from states.skill_context import SkillConfig, SkillObserver
from world_model.skills import SKILLS
from world_model.world import WorldModel

__all__ = ["CompileOnlyError", "CompileOnlySkillContext", "main"]


class CompileOnlyError(SkillStateError):
    """A compile-only skill context was asked to run a skill."""


class UnloadedAction:
    """A skill's interface action type known by its name only: enough to build a leaf state,
    not to make a goal (that needs the generated ``gpsr_interfaces`` type)."""

    def __init__(self, skill: str, name: str) -> None:
        self.skill, self.name = skill, name

    def __repr__(self) -> str:
        return f"UnloadedAction({self.name!r})"

    @property
    def Goal(self) -> Any:  # noqa: N802 - the attribute of a generated action type
        raise CompileOnlyError(f"the {self.skill} skill cannot run: its {self.name} action is not "
                               "loaded (a compile-only context builds machines, it never runs them)")


class CompileOnlySkillContext:
    """A `SkillContextProtocol` without ROS, used only to build a plan machine, never to run it:
    the beliefs and limits are real, the action types are names, and there are no clients."""

    def __init__(self, world: WorldModel, config: SkillConfig | None = None) -> None:
        self.world = world
        self.config = config or SkillConfig()
        self.observers: list[SkillObserver] = []

    def action_type(self, skill: str) -> Any:
        record = SKILLS.get(skill)
        if record is None:
            raise UnknownSkillError(f"the robot has no skill called '{skill}'")
        return UnloadedAction(skill, record.action)

    def client(self, skill: str) -> Any:
        raise CompileOnlyError(f"the {skill} skill cannot be called: this context only compiles plans")

    def sim_now(self) -> float:
        return 0.0

    def belief_time(self) -> float:
        return self.world.now

    def emit(self, kind: str, skill: str, label: str, data: Mapping[str, Any]) -> None:
        """No observers run on a machine that never runs."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m gpsr_smach.compiler", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", help="the command to interpret and compile")
    parser.add_argument("--arena", default="leipzig_2016",
                        help="a shipped arena's name or an arena file (default leipzig_2016)")
    parser.add_argument("--dot", action="store_true", help="print the machine as Graphviz DOT")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Interpret, compile and print; the exit status says how far it got (0, 1 or 2)."""
    args = build_parser().parse_args(argv)
    from gpsr_smach.compiler import PlanCompiler
    from gpsr_smach.errors import CompileError
    from interpretation.interpreter import Interpreter
    from interpretation.results import InterpretationResult
    from world_model.arena import ArenaError, load_arena

    try:
        arena = load_arena(args.arena)
    except (ArenaError, OSError) as exc:
        print(f"gpsr_smach.compiler: {exc}", file=sys.stderr)
        return 2
    result = Interpreter(arena).interpret(args.command)
    if not isinstance(result, InterpretationResult):
        print(f"not understood: {result.reason}", file=sys.stderr)
        return 1
    try:
        plan = PlanCompiler(CompileOnlySkillContext(WorldModel(arena))).compile(result.tasks)
    except CompileError as exc:
        print(f"cannot compile: {exc}", file=sys.stderr)
        return 1
    machine = plan.to_dot() if args.dot else plan.to_text()
    sys.stdout.write(machine if machine.endswith("\n") else machine + "\n")
    return 0
