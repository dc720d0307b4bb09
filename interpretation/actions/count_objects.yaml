# count_objects: count the objects (of a category) on a placement and tell the operator
# (2024 countObjOnPlcmt).
name: count_objects
from: new
forms:
  - params: "[category, placement] / [placement]"
    meaning: >-
      NEW (2024): go to the placement, count the objects (of the category) on it from what the
      camera sees (the head looks along its top; with recovery on also from a lateral step and
      another side of it; what two views show counts once), come back and tell the operator
      the number; without the count_objects skill the task is skipped,
      announced, and never says a number it did not count
decomposition:
  - when: {count: 2}
    requires: {skill: count_objects}
    subtasks:
      - [go_to_placement, $2]
      - [count-objects, $2, $1]
      - [go_to_place, current_loc]
      - [say_answer, count]
  - when: {count: 1}
    requires: {skill: count_objects}
    subtasks:
      - [go_to_placement, $1]
      - [count-objects, $1]
      - [go_to_place, current_loc]
      - [say_answer, count]
confirm:
  - when: {count: 2}
    say: "count the {1} on the {2}"
  - "count the objects on the {1}"
explain:
  - when: {count: 2}
    say: "go to the {2}, count the {1} on it, come back and tell you how many"
  - "go to the {1}, count the objects on it, come back and tell you how many"
announce:
  - when: {count: 2}
    say: "count the {1} on the {2}"
  - "count the objects on the {1}"
evaluation:
  skills: [navigate, count_objects, navigate, say]
  presumes: objects_counted
  judge: said_objects_count
