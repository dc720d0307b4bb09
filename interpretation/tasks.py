"""The task list: the contract between the interpreter and the plan compiler.

A task is the thesis's ``(task (plan user_speech) (action_type get_object)
(params coke kitchen_table) (step 2))``; its JSON form is
``{"plan": "user_speech", "action_type": A, "params": ["coke",
"kitchen_table"], "step": 2}`` (A the action type's name as a JSON string). Both
forms print and parse here, and only here, so every part of the system writes tasks
the same way. The action types are the catalogue's (``interpretation/actions/``).
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

DEFAULT_PLAN = "user_speech"

class TaskFormatError(ValueError):
    """A task list text or JSON that does not have the contract's form."""


@dataclass(frozen=True, slots=True)
class Task:
    """One high-level task: what to do (action_type) with which params, at which step."""

    action_type: str
    params: tuple[str, ...] = ()
    step: int = 1
    plan: str = DEFAULT_PLAN

    def to_sexpr(self) -> str:
        """The thesis's form: ``(task (plan p) (action_type a) (params x y) (step n))``."""
        params = " ".join(self.params)
        return (
            f"(task (plan {self.plan}) (action_type {self.action_type}) "
            f"(params {params}) (step {self.step}))"
        ).replace("(params )", "(params)")

    def to_dict(self) -> dict[str, Any]:
        """The JSON contract's form (a plain dict)."""
        return {
            "plan": self.plan,
            "action_type": self.action_type,
            "params": list(self.params),
            "step": self.step,
        }

    @classmethod
    def from_dict(cls, data: Any) -> Task:
        """Read the JSON contract's form; raise TaskFormatError when it is not one."""
        if not isinstance(data, dict):
            raise TaskFormatError(f"a task must be an object, not {type(data).__name__}")
        try:
            action_type = data["action_type"]
            params = data.get("params", [])
            step = data.get("step", 1)
            plan = data.get("plan", DEFAULT_PLAN)
        except (KeyError, AttributeError) as exc:
            raise TaskFormatError(f"a task needs {exc}") from None
        if not isinstance(action_type, str) or not action_type:
            raise TaskFormatError("a task's action_type must be a non-empty string")
        if not isinstance(params, list) or not all(isinstance(p, str) for p in params):
            raise TaskFormatError("a task's params must be a list of strings")
        if not isinstance(step, int) or isinstance(step, bool) or step < 1:
            raise TaskFormatError("a task's step must be a positive integer")
        if not isinstance(plan, str) or not plan:
            raise TaskFormatError("a task's plan must be a non-empty string")
        return cls(action_type=action_type, params=tuple(params), step=step, plan=plan)

    def compact(self) -> list[Any]:
        """The seed data files' notation: ``[action_type, [params...]]``."""
        return [self.action_type, list(self.params)]


@dataclass(frozen=True)
class TaskList(Sequence[Task]):
    """An ordered list of tasks of one plan, steps numbered 1.. in list order."""

    tasks: tuple[Task, ...] = field(default_factory=tuple)

    @classmethod
    def of(cls, pairs: Iterable[tuple[str, Sequence[str]]], plan: str = DEFAULT_PLAN) -> TaskList:
        """Build from ``(action_type, params)`` pairs, numbering the steps."""
        return cls(
            tuple(Task(a, tuple(p), i, plan) for i, (a, p) in enumerate(pairs, start=1))
        )

    @classmethod
    def from_compact(cls, items: Iterable[Sequence[Any]], plan: str = DEFAULT_PLAN) -> TaskList:
        """Build from the seed files' ``[[action_type, [params]], ...]`` notation."""
        return cls.of(((str(a), [str(p) for p in ps]) for a, ps in items), plan=plan)

    def __len__(self) -> int:
        return len(self.tasks)

    def __iter__(self) -> Iterator[Task]:
        return iter(self.tasks)

    def __getitem__(self, index: Any) -> Any:
        return self.tasks[index]

    def compact(self) -> list[list[Any]]:
        """The seed files' notation, for comparing with golden data."""
        return [t.compact() for t in self.tasks]

    def to_sexpr(self) -> str:
        """One thesis s-expression per line."""
        return "\n".join(t.to_sexpr() for t in self.tasks)

    def to_list(self) -> list[dict[str, Any]]:
        """The JSON contract's form as plain data."""
        return [t.to_dict() for t in self.tasks]

    def to_json(self) -> str:
        """The JSON contract's form as a string (a JSON array of tasks)."""
        return json.dumps(self.to_list())

    @classmethod
    def from_json(cls, text: str | list[Any]) -> TaskList:
        """Parse a JSON array of tasks (a string or already-decoded data)."""
        data: Any = text
        if isinstance(text, str):
            try:
                data = json.loads(text)
            except json.JSONDecodeError as exc:
                raise TaskFormatError(f"not JSON: {exc}") from None
        if not isinstance(data, list):
            raise TaskFormatError("a task list must be a JSON array")
        return cls(tuple(Task.from_dict(d) for d in data))

    @classmethod
    def parse_sexpr(cls, text: str) -> TaskList:
        """Parse one or more ``(task ...)`` s-expressions (any whitespace between)."""
        tree = _parse_sexprs(text)
        tasks = []
        for node in tree:
            if not isinstance(node, list) or not node or node[0] != "task":
                raise TaskFormatError("expected (task ...)")
            fields: dict[str, list[str]] = {}
            for part in node[1:]:
                if not isinstance(part, list) or not part or not isinstance(part[0], str):
                    raise TaskFormatError("a task's fields are (name value...)")
                values = part[1:]
                if not all(isinstance(v, str) for v in values):
                    raise TaskFormatError(f"field {part[0]} holds a nested list")
                fields[part[0]] = [str(v) for v in values]
            if len(fields.get("action_type", [])) != 1:
                raise TaskFormatError("a task needs exactly one action_type")
            step_values = fields.get("step", ["1"])
            if len(step_values) != 1 or not step_values[0].isdigit():
                raise TaskFormatError("a task's step must be a positive integer")
            plan = fields.get("plan", [DEFAULT_PLAN])
            if len(plan) != 1:
                raise TaskFormatError("a task needs exactly one plan")
            tasks.append(
                Task(
                    action_type=fields["action_type"][0],
                    params=tuple(fields.get("params", [])),
                    step=int(step_values[0]),
                    plan=plan[0],
                )
            )
        return cls(tuple(tasks))


def _parse_sexprs(text: str) -> list[Any]:
    """A minimal s-expression reader: atoms are runs of non-space, non-paren characters."""
    tokens = re.findall(r"\(|\)|[^\s()]+", text)
    stack: list[list[Any]] = [[]]
    for tok in tokens:
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if len(stack) == 1:
                raise TaskFormatError("unbalanced ')'")
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok)
    if len(stack) != 1:
        raise TaskFormatError("unbalanced '('")
    return stack[0]
