# deliver_in_position: hand the held object over where the command was given (thesis
# Appendix D.1).
name: deliver_in_position
roles: [release_object]
from: thesis
forms:
  - params: "[object, current_loc]"
    meaning: hand/put the held object there (to the operator, "to me")
decomposition:
  - when: {count: [1, 2]}
    requires: {holding: $1}
    subtasks:
      - [go_to_placement, current_loc]
      # the thesis attends the furniture here; at the command position there is none:
      # the object goes to the operator's hand
      - [move manipulator, operator]
      - [drop manipulator, $1, operator]
confirm:
  - "bring the {1} to you"
explain:
  - when: {first: category}
    say: "hand the {1} I took to you"
  - "hand the {1} to you"
announce:
  - "deliver the {1}"
evaluation:
  skills: [move_arm, release]
  release: handover
  judge: object_delivered
