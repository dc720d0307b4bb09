"""Command mode (no dialogue to confirm in): a reading that is not sure runs only when the
goal allows it, and the summary says how sure the reading was."""

from __future__ import annotations

import pytest

pytest.importorskip("rclpy")

from gpsr_smach.executor import Executor  # noqa: E402
from gpsr_smach.outcomes import CommandOutcome  # noqa: E402
from interpretation.interpreter import Interpreter  # noqa: E402

from .conftest import Rig  # noqa: E402

pytestmark = pytest.mark.timeout(120)

#: a reworded command: the place said first, before the verb
REWORDED = "In the kitchen, find Anna"


def test_a_reading_not_sure_waits_for_the_goal_to_allow_it(rig: Rig) -> None:
    core = Executor(rig.ctx, Interpreter(rig.world.arena))
    try:
        summary = core.execute_command(REWORDED)
        assert summary.outcome == CommandOutcome.NOT_UNDERSTOOD
        assert "did you mean: find anna in the kitchen" in summary.message.lower()
        assert 0 < summary.confidence < 1 and summary.reworded
        assert summary.tasks[0]["action_type"] == "find_person_in_room"
        assert not rig.fake.goals.get("navigate"), "nothing moves for a reading not confirmed"

        summary = core.execute_command(REWORDED, accept_unsure=True)
        # it ran (the fake skills do not see Anna, so the find itself fails)
        assert summary.outcome in (CommandOutcome.SUCCEEDED, CommandOutcome.FAILED), summary.to_dict()
        assert summary.outcomes and summary.to_dict()["confidence"] < 1
        assert rig.fake.goals["navigate"][0].place == "kitchen"
    finally:
        core.close()


def test_a_command_read_as_said_is_sure(rig: Rig) -> None:
    core = Executor(rig.ctx, Interpreter(rig.world.arena))
    try:
        summary = core.execute_command("go to the kitchen")
        assert summary.outcome == CommandOutcome.SUCCEEDED
        assert summary.confidence == 1.0 and not summary.reworded
    finally:
        core.close()
