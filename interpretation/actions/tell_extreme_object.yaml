# tell_extreme_object: tell which object (of a category) on a placement is the biggest,
# heaviest, ... (2024 tellObjPropOnPlcmt, tellCatPropOnPlcmt).
name: tell_extreme_object
from: new
forms:
  - params: "[comparison, placement] / [comparison, placement, category]"
    meaning: >-
      NEW (2024): tell the operator which object (of the category) on the placement is the
      `biggest`, `largest`, `smallest`, `heaviest`, `lightest` or `thinnest`. The robot cannot
      compare objects yet: the task is skipped, announced ("I cannot tell which is the heaviest
      object on the desk yet: I have no skill to compare objects"); it never names an object it
      did not compare
decomposition:
  # with the skill, it goes and looks, then compares (its subtask comes with the skill)
  - when: {count: [2, 3]}
    requires: {skill: compare_objects}
    subtasks:
      - [go_to_placement, $2]
      - [attend, $2]
confirm:
  - when: {count: 3}
    say: "tell you which is the {1} of the {3} on the {2}"
  - "tell you which is the {1} object on the {2}"
explain:
  - when: {count: 3}
    say: "tell you that I cannot compare the {3} on the {2} yet"
  - "tell you that I cannot compare the objects on the {2} yet"
announce:
  - when: {count: 3}
    say: "tell which is the {1} of the {3} on the {2}"
  - "tell which is the {1} object on the {2}"
evaluation:
  skills: [navigate, find_objects, compare_objects, say]
