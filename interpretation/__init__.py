"""Command understanding: arena vocabulary, grammar, tokens and templates to a task list (no ROS).

The executor's use::

    from world_model.arena import load_arena
    from interpretation import Interpreter

    interpreter = Interpreter(load_arena("leipzig_2016"))   # once per arena
    result = interpreter.interpret("find a person in the kitchen and answer a question")
    if result.ok:
        result.tasks          # TaskList of Task(action_type, params, step, plan)
        result.paraphrase     # "You want me to ... Is that right?"
    else:
        result.reason         # "I don't know the room 'garage'."

``interpret`` never raises. Modules: ``vocabulary`` (lexicon + arena nouns),
``tokens`` (spaCy keyword substitution), ``syntax`` (tags, clauses),
``templates`` (data templates, scoring), ``interpreter``, ``paraphrase``,
``tasks`` (the task list contract), ``actions`` (the action catalogue: one record
per action_type, read by both sides), ``results``, ``fallback`` (optional trained
pipeline), ``generate`` (command generators with ground truth: the 2015/2016 grammars and the
2024-2026 command set, whose strict reader ``generate.match2024`` gives the truth of a line),
``cli``.
Names are imported lazily so ``interpretation.tasks`` does not load spaCy.
"""

from __future__ import annotations

from typing import Any

__all__ = ["InterpretationError", "InterpretationResult", "Interpreter", "Task", "TaskList"]


def __getattr__(name: str) -> Any:
    if name == "Interpreter":
        from .interpreter import Interpreter

        return Interpreter
    if name in ("InterpretationError", "InterpretationResult"):
        from . import results

        return getattr(results, name)
    if name in ("Task", "TaskList"):
        from . import tasks

        return getattr(tasks, name)
    raise AttributeError(f"module 'interpretation' has no attribute {name!r}")
