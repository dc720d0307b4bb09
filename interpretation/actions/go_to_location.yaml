# go_to_location: go to a place and stay there (new in the interpretation package, for the
# 2016 Category I commands).
name: go_to_location
from: new
roles: [go_to_place]
forms:
  - params: "[place]"
    meaning: >-
      NEW: navigate to a room, placement or beacon and stay there; produced only when no later
      task of the command already goes there (2016 "go to the bar, find emma in the sink, …");
      `room`: the room the operator named (`ask_operator [room]`)
decomposition:
  - when: {count: 1}
    done_if: {at: $1, message: "I am already {1:place}"}
    subtasks:
      - [go_to_place, $1]
confirm:
  - "go to the {1}"
explain:
  - when: {first: marker}
    say: "go to the {1} you name"
  - "go to the {1}"
evaluation:
  skills: [navigate]
  judge: robot_at
