# update_object_location: what the command says about where something is; go there
# (thesis Appendix D.1). Always followed by get_object of the same thing.
name: update_object_location
from: thesis
forms:
  - params: "[object, place]"
    meaning: >-
      the object is believed to be at the place (a placement, or a room when only the room was
      said): go there. Always followed by `get_object` with the same object
  - params: "[category, place]"
    meaning: >-
      NEW (2024): an object of the category (`drinks`) is at the place: go there (nothing is
      believed of a category). Followed by `get_object [category, place]`
  - params: "[person, room]"
    meaning: >-
      the person (`man`: the person found; `man_call`; or a name) is in the room: go there.
      Followed by `get_object [person ...]` (follow)
decomposition:
  - when: {count: 2, first: person}
    subtasks:
      - [go_to_place, $2]
  - when: {count: 2}
    done_if: {holding: $1, message: "I already have the {1}"}   # nothing to go and fetch
    subtasks:
      # `update_belief` (new) records what the command says before the robot goes there
      - [update_belief, $1, $2]
      - [go_to_place, $2]
confirm:
  # with the get_object of the same thing that always follows, one phrase says both
  - when: {count: 2, first: person, next: get_object, same_first: true}
    say: "find {1:person} {2:place} and follow {1:pronoun} to the {next.2}"
  - when: {count: 2, first: person, next: get_object, same_first: true}
    say: "find {1:person} {2:place} and follow {1:pronoun}"
  - when: {count: 2, first: category, second: room, next: get_object, same_first: true}
    say: "find one of the {1} in the {2}"
    names_object: 1
  - when: {count: 2, first: category, next: get_object, same_first: true}
    say: "get one of the {1} from the {2}"
    names_object: 1
  - when: {count: 2, second: room, next: get_object, same_first: true}
    say: "find the {1} in the {2}"
    names_object: 1
  - when: {count: 2, next: get_object, same_first: true}
    say: "get the {1} from the {2}"
    names_object: 1
  - when: {count: 2, first: category}
    say: "go where the {1} are, {2:place}"
  - when: {count: 2}
    say: "go where the {1} is, {2:place}"
explain:
  - when: {first: category}
    say: "go to the {2}, where I expect to find some {1}"
  - "go to the {2}, where I expect the {1}"
  - "go where I expect the {1}"
staging:
  - when: {count: 2}
    put: $1
    at: $2
evaluation:
  skills: [navigate]
  presumes: object_there
