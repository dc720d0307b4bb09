# tell_extreme_object: tell which object (of a category) on a placement is the biggest,
# heaviest, ... (2024 tellObjPropOnPlcmt, tellCatPropOnPlcmt).
name: tell_extreme_object
from: new
forms:
  - params: "[comparison, placement] / [comparison, placement, category]"
    meaning: >-
      NEW (2024): go to the placement, see every object (of the category) on it (the
      count_objects skill's looks along its top), and tell the operator which is the `biggest`,
      `largest`, `smallest`, `heaviest`, `lightest` or `thinnest`, judged from the arena's sizes
      and masses of the objects seen (`world_model.attributes.comparison_key`); it never names
      an object it did not see there
decomposition:
  - when: {count: 3}
    requires: {skill: count_objects}
    subtasks:
      - [go_to_placement, $2]
      - [count-objects, $2, $3]
      - [compare-objects, $1, $2, $3]
      - [go_to_place, current_loc]
      - [say_answer, comparison]
  - when: {count: 2}
    requires: {skill: count_objects}
    subtasks:
      - [go_to_placement, $2]
      - [count-objects, $2]
      - [compare-objects, $1, $2]
      - [go_to_place, current_loc]
      - [say_answer, comparison]
confirm:
  - when: {count: 3}
    say: "tell you which is the {1} of the {3} on the {2}"
  - "tell you which is the {1} object on the {2}"
explain:
  - when: {count: 3}
    say: "go to the {2}, look at the {3} on it, come back and tell you which is the {1}"
  - "go to the {2}, look at the objects on it, come back and tell you which is the {1}"
announce:
  - when: {count: 3}
    say: "tell which is the {1} of the {3} on the {2}"
  - "tell which is the {1} object on the {2}"
evaluation:
  skills: [navigate, count_objects, navigate, say]
  presumes: objects_compared
  judge: said_extreme
