# find_person_in_room: go to a place and find a person there (thesis Appendix D.1).
name: find_person_in_room
from: thesis
roles: [find_person]
forms:
  - params: "[place]"
    meaning: go to the place (room, beacon or placement) and find a person (anyone) there, and approach them
  - params: "[person, place]"
    meaning: >-
      go to the place and find that person there (`person` is an arena name, or `man_call`: the
      person calling/waving), and approach them when a later task hands them something or talks
      with them (`handover_object`, `wait_for_user_instruction`)
decomposition:
  - when: {count: 1}
    subtasks:
      - [go_to_place, $1]
      - [find-object, person, $1]
      - [go_to_person, person]
  - when: {count: 2}
    subtasks:
      - [go_to_place, $2]
      - [find-object, $1, $2]
      # the thesis stops here; a person who is to receive something, or to be heard, must be approached
      - {subtask: [go_to_person, $1], only_if: meets}
confirm:
  - when: {count: 2, next: handover_object}
    say: "hand {next.1:thing} to {1:person} {2:place}"
  - when: {count: 1}
    say: "find a person {1:place}"
  - when: {count: 2}
    say: "find {1:person} {2:place}"
explain:
  - "look for {1:title} in the {2} and approach"
  - "look for a person in the {1} and approach"
staging:
  - when: {count: 1}
    person: man
    at: $1
  - when: {count: 2}
    person: $1
    at: $2
evaluation:
  skills: [navigate, find_people, navigate]
