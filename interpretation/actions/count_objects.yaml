# count_objects: count the objects (of a category) on a placement and tell the operator
# (2024 countObjOnPlcmt).
name: count_objects
from: new
forms:
  - params: "[category, placement] / [placement]"
    meaning: >-
      NEW (2024): count the objects (of the category) on the placement and tell the operator.
      The robot has no counting skill yet: the task is skipped, announced ("I cannot count the
      drinks on the bookcase yet: I have no skill to count objects"); it never says a number
      it did not count
decomposition:
  # with the skill, it goes and looks, then counts (its subtask comes with the skill)
  - when: {count: 2}
    requires: {skill: count_objects}
    subtasks:
      - [go_to_placement, $2]
      - [attend, $2]
  - when: {count: 1}
    requires: {skill: count_objects}
    subtasks:
      - [go_to_placement, $1]
      - [attend, $1]
confirm:
  - when: {count: 2}
    say: "count the {1} on the {2}"
  - "count the objects on the {1}"
explain:
  - when: {count: 2}
    say: "tell you that I cannot count the {1} on the {2} yet"
  - "tell you that I cannot count the objects on the {1} yet"
announce:
  - when: {count: 2}
    say: "count the {1} on the {2}"
  - "count the objects on the {1}"
evaluation:
  skills: [navigate, find_objects, count_objects, say]
