# handover_object: hand the held object to the person found before (thesis Appendix D.1).
name: handover_object
from: thesis
roles: [hand_over, release_object]
forms:
  - params: "[object]"
    meaning: hand the held object to the person found by the preceding `find_person_in_room [person, place]`
decomposition:
  - when: {count: 1}
    requires: {holding: $1, person_found: true}
    subtasks:
      - [move manipulator, person]
      - [drop manipulator, $1, person]
confirm:
  - "hand over the {1}"
explain:
  - when: {first: category}
    say: "hand the {1} I took over"
  - "hand the {1} over"
announce:
  - "hand over the {1}"
evaluation:
  skills: [move_arm, release]
  release: handover
  presumes: person_before
  judge: object_handed
