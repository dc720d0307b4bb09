"""One source for the attempt budget and the executor node's parameter defaults: the node's
defaults are the dataclasses' (Behaviours, SkillLimits, SessionConfig, SessionModeConfig)."""

from __future__ import annotations

import pytest

from gpsr_smach.behaviours import Behaviours
from gpsr_smach.dialogue.session_config import SessionConfig, SessionModeConfig
from gpsr_smach.evaluation.config import EvaluationConfig, parse_config
from gpsr_smach.executor import COMMAND_TIMEOUT_S, Executor
from states.skill_context import LONG_SKILL_TIMEOUT, SkillConfig, SkillLimits
from world_model.skills import DEFAULT_ATTEMPTS


def test_the_attempt_budget_has_one_default() -> None:
    assert DEFAULT_ATTEMPTS == 4
    assert Behaviours().attempts == SkillConfig().attempts == SkillConfig.with_timeouts().attempts \
        == EvaluationConfig().attempts == DEFAULT_ATTEMPTS


def test_the_executor_nodes_defaults_come_from_the_dataclasses() -> None:
    pytest.importorskip("rclpy")
    from gpsr_smach.node.executor_node import BEHAVIOUR_NAMES, PARAMETERS

    behaviours, limits, mode = Behaviours(), SkillLimits(), SessionModeConfig()
    assert {n: PARAMETERS[n] for n in BEHAVIOUR_NAMES} == {n: getattr(behaviours, n) for n in BEHAVIOUR_NAMES}
    assert PARAMETERS["skill_timeout"] == limits.sim_timeout
    assert PARAMETERS["server_wait"] == limits.server_wait
    assert PARAMETERS["long_skill_timeout"] == LONG_SKILL_TIMEOUT
    assert PARAMETERS["command_timeout"] == COMMAND_TIMEOUT_S
    session = SessionConfig()
    assert (PARAMETERS["confirm"], PARAMETERS["wait_for_door"], PARAMETERS["waiting_pose"],
            PARAMETERS["return_to_operator"], PARAMETERS["listen_timeout"]) == \
        (session.confirm, session.wait_for_door, session.go_to_waiting_pose, session.return_to_operator,
         session.listen_timeout)
    assert (PARAMETERS["session_start_wait"], PARAMETERS["session_busy_wait"]) == (mode.start_wait, mode.busy_wait)


def test_the_executor_and_the_evaluation_cli_default_to_the_same_bounds() -> None:
    import inspect

    assert inspect.signature(Executor).parameters["command_timeout"].default == COMMAND_TIMEOUT_S
    assert parse_config([]).attempts == DEFAULT_ATTEMPTS
