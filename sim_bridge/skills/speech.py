"""Speech skills: say (the words go out with the sim time, and the listeners react) and
listen (what is said to the robot next, or NO_SPEECH at the timeout)."""

from __future__ import annotations

from sim_bridge.simulation import (
    SPEECH_WORDS_PER_SECOND,
    SkillContext,
    SkillResult,
    Utterance,
)
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.skills.navigation import _reason_of
from world_model.reasons import Reason

DEFAULT_LISTEN_TIMEOUT = 10.0


def say(sim: Sim, ctx: SkillContext, text: str = "") -> SkillResult:
    """Speak a sentence: it takes sim time by its length."""
    if not text.strip():
        return SkillResult.fail(Reason.INVALID_GOAL, "nothing to say", duration=0.0)
    duration = max(0.5, len(text.split()) / SPEECH_WORDS_PER_SECOND)
    with sim.lock:
        start = sim.now
        sim.robot_says(text, start + duration)
    status = sim.sleep(duration, ctx)
    if status == "timeout":
        return SkillResult.ok("said", duration=duration)
    reason, msg = _reason_of(status)
    return SkillResult.fail(reason, f"speaking {msg}", duration=sim.now - start)


def listen(sim: Sim, ctx: SkillContext, timeout: float = 0.0, expected: list[str] | None = None) -> SkillResult:
    """Wait for what someone says to the robot next."""
    timeout = timeout or DEFAULT_LISTEN_TIMEOUT
    with sim.lock:
        since = sim.conversation.listen_since(sim.now)
        start = sim.now
    found: list[Utterance] = []
    last = [start]

    def heard() -> bool:
        if sim.now - last[0] >= 1.0:
            last[0] = sim.now
            ctx.feedback({"elapsed": sim.now - start})
        u = sim.next_heard(since)
        if u is not None:
            found.append(u)
            return True
        return False

    status = sim.wait_until(heard, timeout, ctx)
    if status == "timeout":
        return SkillResult.fail(Reason.NO_SPEECH, "I heard nothing", text="", speaker="")
    if status != "ok":
        reason, msg = _reason_of(status)
        return SkillResult.fail(reason, f"listening {msg}", text="", speaker="")
    with sim.lock:
        text, reason = sim.hear(found[0])
    if reason == Reason.NO_SPEECH:
        return SkillResult.fail(Reason.NO_SPEECH, "I could not make out what was said", text="", speaker="")
    return SkillResult.ok(f"heard {text!r}", text=text, speaker=found[0].speaker)
