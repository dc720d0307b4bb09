# put_object_in_location: put the held object on a placement (thesis Appendix D.1).
name: put_object_in_location
roles: [release_object]
from: thesis
forms:
  - params: "[placement, object]"
    meaning: >-
      go to the placement and put the held object on it (a category word: the object an earlier
      `get_object [category, ...]` chose)
  - params: "[room, object]"
    meaning: >-
      the command named a room, not a placement (2016 Category III): put the object on a
      placement of the room the robot chooses (where the object's category usually is, else the
      room's first placement by name), and say which ("I put the coke on the bookcase")
decomposition:
  - when: {count: 2, first: room}   # a room given to the placement subtasks: the one chosen in it
    requires: {holding: $2}
    subtasks:
      - [choose_placement, $1, $2]
      - [go_to_placement, $1]
      - [attend, $1]
      - [move manipulator, place, $1]
      - [drop manipulator, $2, $1]
      - [say_placed, $2, $1]
  - when: {count: 2}
    requires: {holding: $2}
    subtasks:
      - [go_to_placement, $1]
      - [attend, $1]
      - [move manipulator, place, $1]
      - [drop manipulator, $2, $1]
confirm:
  - when: {count: 2, first: room}
    say: "put {2:thing} in the {1}"
  - when: {count: 2}
    say: "put {2:thing} on the {1}"
explain:
  - when: {first: room, second: category}
    say: "put the {2} I took on a placement of the {1}"
  - when: {first: room}
    say: "put the {2} on a placement of the {1}"
  - when: {second: category}
    say: "put the {2} I took on the {1}"
  - "put the {2} on the {1}"
  - "put it on the {1}"
announce:
  - when: {first: room}
    say: "put the {2} in the {1}"
  - "put the {2} on the {1}"
  - "put the object on the {1}"
evaluation:
  skills: [navigate, release]
  release: place
  judge: object_placed
