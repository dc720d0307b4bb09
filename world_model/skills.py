"""The robot's skills, one record each: the one table every side reads (no ROS).

A skill is a ROS 2 action served under ``/gpsr/skills/<name>``. Its record names the
interface type (``gpsr_interfaces/action/<action>.action``), the leaf state that calls it
(``states``) and the simulator function that serves it (``sim_bridge``) by dotted paths,
so that this module imports neither side and each side resolves only its own strings:
`states` and `sim_bridge` never import each other. A test keeps the records equal to the
interface package's .action files.

Adding a skill: its .action file, its server function, its leaf state and one record here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

#: Where the skills' action servers live: ``<namespace>/<skill name>``.
SKILL_NAMESPACE = "/gpsr/skills"

#: The budget of attempts of one skill call: the first and three retries, as in the thesis's
#: story of the person found at the fourth look. The one default of the executor's
#: behaviours, its skill config, its node parameter and the evaluation.
DEFAULT_ATTEMPTS = 4


@dataclass(frozen=True)
class SkillRecord:
    """One skill: its name, interface action type, leaf state and simulator server.

    - ``name``: the skill's name, the last part of its action server's name;
    - ``action``: the action type's name in ``gpsr_interfaces.action`` (e.g. "Navigate");
    - ``state``: the leaf state class, ``"module.Class"`` under ``states``;
    - ``server``: the simulator's skill function, ``"module.function"`` under ``sim_bridge``;
    - ``long``: whether the skill legitimately takes long (following, guiding, waiting, listening),
      so its calls get the longer time bound.
    """

    name: str
    action: str
    state: str
    server: str
    long: bool = False


SKILL_RECORDS: tuple[SkillRecord, ...] = (
    SkillRecord("navigate", "Navigate", "states.navigate.NavigateState",
                "sim_bridge.skills.navigation.navigate"),
    SkillRecord("look", "Look", "states.look.LookState", "sim_bridge.skills.sensing.look"),
    SkillRecord("find_objects", "FindObjects", "states.find_objects.FindObjectsState",
                "sim_bridge.skills.sensing.find_objects"),
    SkillRecord("find_people", "FindPeople", "states.find_people.FindPeopleState",
                "sim_bridge.skills.sensing.find_people"),
    SkillRecord("attend", "Attend", "states.attend.AttendState", "sim_bridge.skills.navigation.attend"),
    SkillRecord("move_arm", "MoveArm", "states.move_arm.MoveArmState",
                "sim_bridge.skills.manipulation.move_arm"),
    SkillRecord("grasp", "Grasp", "states.grasp.GraspState", "sim_bridge.skills.manipulation.grasp"),
    SkillRecord("release", "Release", "states.release.ReleaseState",
                "sim_bridge.skills.manipulation.release"),
    SkillRecord("follow_person", "FollowPerson", "states.follow_person.FollowPersonState",
                "sim_bridge.skills.navigation.follow_person", long=True),
    SkillRecord("guide_person", "GuidePerson", "states.guide_person.GuidePersonState",
                "sim_bridge.skills.navigation.guide_person", long=True),
    SkillRecord("say", "Say", "states.say.SayState", "sim_bridge.skills.speech.say"),
    SkillRecord("listen", "Listen", "states.listen.ListenState", "sim_bridge.skills.speech.listen",
                long=True),
    SkillRecord("wait_for_door", "WaitForDoor", "states.wait_for_door.WaitForDoorState",
                "sim_bridge.skills.navigation.wait_for_door", long=True),
    SkillRecord("describe_person", "DescribePerson", "states.describe_person.DescribePersonState",
                "sim_bridge.skills.describing.describe_person"),
    SkillRecord("learn_person", "LearnPerson", "states.learn_person.LearnPersonState",
                "sim_bridge.skills.describing.learn_person"),
    SkillRecord("count_objects", "CountObjects", "states.count_objects.CountObjectsState",
                "sim_bridge.skills.counting.count_objects"),
    SkillRecord("count_people", "CountPeople", "states.count_people.CountPeopleState",
                "sim_bridge.skills.counting.count_people"),
)

#: The records by skill name, in the table's order.
SKILLS: Mapping[str, SkillRecord] = MappingProxyType({r.name: r for r in SKILL_RECORDS})

#: The names of the skills that legitimately take long.
LONG_SKILLS: tuple[str, ...] = tuple(r.name for r in SKILL_RECORDS if r.long)


class UnknownSkill(KeyError):
    """A name that is no skill of the registry."""


def skill(name: str) -> SkillRecord:
    """The record of one skill; `UnknownSkill` if there is none of that name."""
    try:
        return SKILLS[name]
    except KeyError:
        raise UnknownSkill(f"the robot has no skill called '{name}'") from None


def split_dotted(path: str) -> tuple[str, str]:
    """``"package.module.Name"`` -> ``("package.module", "Name")``, for a side resolving a record."""
    module, _, name = path.rpartition(".")
    if not module or not name:
        raise ValueError(f"not a dotted path to a module attribute: {path!r}")
    return module, name
