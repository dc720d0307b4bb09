"""The robot's sentences that belong to no action type: its own facts, the dialogue's frames
and the frames of answers and failures. An action type's own phrases (confirmation,
explanation, "already done" messages) stay in its record (`interpretation/actions/*.yaml`).

Plain strings and string functions: the plan core, the dialogue and the demo all read them,
so one sentence is worded in one place.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Mapping
from typing import Any

from gpsr_smach.outcomes import CommandOutcome, TaskOutcome
from world_model.attributes import GESTURE_PHRASES, Gesture
from world_model.reasons import Reason

# --------------------------------------------------------------------------- said to the operator

# Phrases the scripted operator's default rules react to (sim_bridge/operator.py): the ready
# announcement asks for a command, "please repeat" for the last sentence again, "is that right"
# for a confirmation. Nothing else the session says may contain them.
READY = "I am ready for your command."
ASK_AGAIN = "Sorry. Please give me your command again."
GIVE_UP = "I could not understand that command three times, so I will drop it."
CONFIRM_ASK = "Please say robot yes or robot no."
#: After a plan explanation: "is that right" makes the operator confirm it.
SHALL_I = "Shall I do it? Is that right?"
#: The same rules answer a found person's script: "your question" makes them ask theirs, "I did
#: not understand" (`sorry_phrase`) makes them say it again.
QUESTION_READY = "I am ready for your question."
QUESTION_AGAIN = "Please ask your question again."
#: A wait_for_user_instruction with nothing to tell; it reads as the ready announcement, so the
#: operator gives the next command.
INSTRUCTION_READY = "I am ready."

WILL_DO = "OK, I will do it."
GOODBYE = "Goodbye."
NOT_AT_WAITING_POSE = "I could not reach the waiting position; I will wait for commands here."
NOTHING_TO_CONFIRM = "I have no command to confirm or explain right now."
NOT_CONFIRMED = "I did not get a clear answer, so I will not do it."
CHECK_UNREACHABLE = "I could not get there to check."

#: How a command went, by its outcome (`command_head`).
COMMAND_HEADS: dict[str, str] = {CommandOutcome.SUCCEEDED: "I finished the command.",
                                 CommandOutcome.FAILED: "I could not finish the command.",
                                 CommandOutcome.CANCELLED: "The command was cancelled."}


def not_understood(reason: str, attempts_left: bool) -> str:
    """The interpreter's reason, then a request to repeat (or, out of attempts, `GIVE_UP`)."""
    return f"{reason} Please repeat the command." if attempts_left else f"{reason} {GIVE_UP}"


def explained(explanation: str) -> str:
    return f"{explanation} {SHALL_I}"


def answered_then_confirm(answer: str, paraphrase: str) -> str:
    """An answer given while a command waits for its confirmation, then the paraphrase again."""
    return f"{answer} Now, {paraphrase[:1].lower()}{paraphrase[1:]}"


def going_to_check(believed: str) -> str:
    return f"{believed} Let me go and check."


def command_head(outcome: str) -> str:
    return COMMAND_HEADS.get(str(outcome), f"The command {outcome}.")


def report_sentence(summary: Mapping[str, Any]) -> str:
    """How a command went (a command summary), task by task, in the robot's words."""
    parts = []
    for o in summary.get("outcomes", []):
        what = str(o.get("action_type", "task")).replace("_", " ")
        outcome = o.get("outcome")
        if outcome == TaskOutcome.SUCCEEDED:
            parts.append(f"step {o.get('step')}, {what}, done")
        elif outcome == TaskOutcome.SKIPPED:
            parts.append(f"step {o.get('step')}, {what}, skipped")
        else:
            why = o.get("message") or str(o.get("reason") or "").lower().replace("_", " ")
            parts.append(f"step {o.get('step')}, {what}, {outcome}" + (f": {why}" if why else ""))
    head = command_head(summary.get("outcome", CommandOutcome.FAILED))
    return head + (" " + "; ".join(parts) + "." if parts else "")


# --------------------------------------------------------------------------- answers

NO_ANSWER = "I am sorry, I do not know the answer to that question."
CANNOT_ANSWER = "I cannot answer that."


def cannot_answer(why: object) -> str:
    return f"I cannot answer that ({why})."


def sorry_phrase(reason: str) -> str:
    """What the robot says before asking again."""
    return "Sorry, I did not understand." if reason == Reason.NOT_UNDERSTOOD else "Sorry, I did not hear you."


# --------------------------------------------------------------------------- a task that failed

GO_ON = "I will go on with the next task."
SKIP = "I will skip it."
COULD_NOT = f"I could not do it. {GO_ON}"


def skipped(why: str) -> str:
    return f"{why}. {SKIP}"


def lacks_skill(verb: str, skill: str) -> str:
    """A task whose variant needs a skill the robot does not have (``requires: {skill}``):
    "I cannot count the drinks on the bookcase yet: I have no skill to count objects"."""
    return f"I cannot {verb} yet: I have no skill to {skill.replace('_', ' ')}"


def will_say_cannot(verb: str) -> str:
    """Such a task in the plan explanation (an infinitive, as the subtasks' phrases)."""
    return f"tell you that I cannot {verb} yet"


# --------------------------------------------------------------------------- what the command left unsaid


def which_do_you_mean(marker: str, purposes: list[str]) -> str:
    """The question for a word the command left open ("the room"), naming what it is for:
    "You asked me to guide Noah to the room. Which room do you mean?"."""
    word = marker.replace("_", " ")
    if not purposes:
        return f"Which {word} do you mean?"
    said = purposes[0] if len(purposes) == 1 else ", ".join(purposes[:-1]) + " and " + purposes[-1]
    return f"You asked me to {said}. Which {word} do you mean?"


def told(name: str) -> str:
    """Said back once the operator named it."""
    return f"The {name}, thank you."


def unknown_marker(marker: str) -> str:
    """Why a task that needs what the operator did not name cannot run."""
    return f"I do not know which {marker.replace('_', ' ')} you mean"


def found_one(obj: str) -> str:
    """Said when a search for any object of a category chose one."""
    return f"I found the {obj}. I will take it."


def placed(obj: str, placement: str) -> str:
    """Said after putting an object on the placement the robot chose in a room."""
    return f"I put the {obj} on the {placement}."


# --------------------------------------------------------------------------- people


def follow_me(place: str) -> str:
    """Said before guiding a person."""
    return f"Please follow me to the {place}."


def come_along(place: str) -> str:
    """Said to a guided person who stopped or fell behind, before guiding them on."""
    return f"Please come along with me to the {place}."


def greeting(name: str, facts: Mapping[str, str]) -> str:
    """What the robot says to greet a person ("" for a name it does not know)."""
    me = facts.get("name", "a service robot")
    team = facts.get("team")
    return f"Hello{' ' + name if name else ''}! My name is {me}" + (f", of team {team}" if team else "") + \
        ". Nice to meet you."


def ask_name(facts: Mapping[str, str]) -> str:
    """What the robot asks a person it gets to know."""
    return f"Hello, my name is {facts.get('name', 'a service robot')}. What is your name?"


def nice_to_meet(name: str) -> str:
    return f"Nice to meet you, {name}. I will remember your face."


#: How a gesture value is said in a sentence ("The person in the kitchen is ...").
GESTURE_WORDS: dict[str, str] = {
    **{str(g): said for g, said in GESTURE_PHRASES.items()},
    "rising_left_arm": GESTURE_PHRASES[Gesture.RAISING_LEFT_ARM],   # 2016's wording
    "rising_right_arm": GESTURE_PHRASES[Gesture.RAISING_RIGHT_ARM]}


def person_is_called(where: str, name: str) -> str:
    return f"The person {where} is {name}."


def person_gesture(where: str, gesture: str) -> str:
    """What the robot tells of the gesture it saw ("" when it saw none)."""
    if not gesture.strip():
        return f"I did not see the person {where} make any gesture."
    value = "_".join(gesture.lower().split())
    return f"The person {where} is {GESTURE_WORDS.get(value, gesture.replace('_', ' '))}."


def person_posture(where: str, posture: str) -> str:
    """What the robot tells of the posture it judged ("" when it could not judge one)."""
    if not posture.strip():
        return f"I could not see how the person {where} holds themselves."
    return f"The person {where} is {posture.replace('_', ' ')}."


def counted(count: int, one: str, many: str, where: str) -> str:
    """The count the robot tells: "I counted 3 drinks on the bookcase." ``one`` and ``many``
    say what was counted ("drink"/"drinks", "person who is sitting"/"people who are
    sitting"), ``where`` is "on the bookcase" / "in the kitchen"."""
    if count == 0:
        return f"I did not see any {many} {where}."
    return f"I counted one {one} {where}." if count == 1 else f"I counted {count} {many} {where}."


def released_with(thing: str, hand: str, to: str | None = None) -> str:
    """What the robot says after letting go of one of two objects it held, naming the hand:
    "I put the soap down with my left hand." ``to``: None when placed, "you" (the operator),
    a name, or "" for a person it does not name."""
    if to is None:
        return f"I put the {thing} down with my {hand} hand."
    if to == "you":
        return f"I gave you the {thing} with my {hand} hand."
    if not to:
        return f"I handed the {thing} over with my {hand} hand."
    return f"I handed the {thing} to {to} with my {hand} hand."


def cannot_take(verb: str, full: str) -> str:
    """A take refused before it starts: "I cannot get the coke because my hands are full: ..."."""
    return f"I cannot {verb} because {full}"


# --------------------------------------------------------------------------- the robot's facts

JOKE = "Why did the robot go on holiday? It needed to recharge its batteries."


def robot_fact(facts: Mapping[str, str], fact: str, now: dt.datetime) -> str:
    """One of the robot's facts (an arena's ``robot_facts``) or the clock, as a sentence: the
    answer to a question ("what is your name") and what a wait_for_user_instruction tells."""
    name = facts.get("name", "a service robot")
    team = facts.get("team", "my team")
    if fact in ("the_time", "what_time_is_it"):
        return f"It is {now.strftime('%H:%M')}."
    if fact in ("the_date", "what_day_is_today"):
        return f"Today is {now.strftime('%A, %B')} {now.day}, {now.year}."
    if fact == "what_day_is_tomorrow":
        tomorrow = now + dt.timedelta(days=1)
        return f"Tomorrow is {tomorrow.strftime('%A, %B')} {tomorrow.day}."
    if fact == "the_day_of_the_month":
        return f"Today is the {_ordinal(now.day)} of {now.strftime('%B')}."
    if fact == "the_day_of_the_week":
        return f"Today is {now.strftime('%A')}."
    if fact == "your_name":
        return f"My name is {name}."
    if fact in ("the_name_of_your_team", "your_teams_name"):
        return f"My team is called {team}."
    if fact == "your_teams_country":
        country = facts.get("country")
        return f"My team is from {country}." if country else "I don't know which country my team is from."
    if fact == "your_teams_affiliation":
        lab = facts.get("lab")
        return f"My team belongs to the {lab}." if lab else "I don't know my team's affiliation."
    if fact == "something_about_yourself":
        lab = facts.get("lab")
        return f"I am {name}, a service robot of team {team}" + (f" of the {lab}." if lab else ".")
    if fact == "a_joke":
        return JOKE
    return f"I don't know how to tell you {fact.replace('_', ' ')}."


def _ordinal(n: int) -> str:
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"
