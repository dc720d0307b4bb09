# put_object_in_location: put the held object on a placement (thesis Appendix D.1).
name: put_object_in_location
from: thesis
forms:
  - params: "[placement, object]"
    meaning: go to the placement and put the held object on it
decomposition:
  - when: {count: 2}
    requires: {holding: $2}
    subtasks:
      - [go_to_placement, $1]
      - [attend, $1]
      - [move manipulator, place, $1]
      - [drop manipulator, $2, $1]
confirm:
  - when: {count: 2}
    say: "put {2:thing} on the {1}"
explain:
  - "put the {2} on the {1}"
  - "put it on the {1}"
announce:
  - "put the {2} on the {1}"
  - "put the object on the {1}"
evaluation:
  skills: [navigate, release]
  release: place
