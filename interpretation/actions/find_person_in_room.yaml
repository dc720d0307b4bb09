# find_person_in_room: go to a place and find a person there (thesis Appendix D.1), and the
# described person of the 2024 commands (a gesture, a posture, or clothes).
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
      with them (`handover_object`, `wait_for_user_instruction`); the place `room` is the room the
      operator named (`ask_operator [room]`)
  - params: "[man, place, gesture]"
    meaning: >-
      NEW (2024): as `[person, place]`, for a person making the gesture (`waving`,
      `raising_left_arm`, `raising_right_arm`, `pointing_left`, `pointing_right`): the person
      search looks for it
  - params: "[man, place, posture] / [man, place, colour, garment]"
    meaning: >-
      NEW (2024): a person in the posture (`standing`, `sitting`, `lying`) or wearing the clothes
      (`red`, `jacket`): the person search judges them from what the camera sees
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
  - when: {count: 3}                       # a gesture or a posture: the person search looks for it
    subtasks:
      - [go_to_place, $2]
      - [find-object, $1, $2, $3]
      - {subtask: [go_to_person, $1], only_if: meets}
  - when: {count: 4}                       # clothes: colour and garment
    subtasks:
      - [go_to_place, $2]
      - [find-object, $1, $2, $3, $4]
      - {subtask: [go_to_person, $1], only_if: meets}
confirm:
  - when: {count: 2, next: handover_object}
    say: "hand {next.1:thing} to {1:person} {2:place}"
  - when: {count: 3, third: posture, next: handover_object}
    say: "hand {next.1:thing} to a {3} person {2:place}"
  - when: {count: 3, next: handover_object}
    say: "hand {next.1:thing} to a person {3} {2:place}"
  - when: {count: 4, next: handover_object}
    say: "hand {next.1:thing} to a person wearing a {3} {4} {2:place}"
  - when: {count: 1}
    say: "find a person {1:place}"
  - when: {count: 2}
    say: "find {1:person} {2:place}"
  - when: {count: 3, third: posture}
    say: "find a {3} person {2:place}"
  - when: {count: 3}
    say: "find a person {3} {2:place}"
  - when: {count: 4}
    say: "find a person wearing a {3} {4} {2:place}"
explain:
  - when: {count: 4}
    say: "look for a person wearing a {3} {4} in the {2}"
  - when: {count: 3, third: posture}
    say: "look for a {3} person in the {2}"
  - when: {count: 3}
    say: "look for a person who is {3} in the {2}"
  - when: {count: 2, second: marker}
    say: "look for {1:title} in the {2} you name and approach"
  - "look for {1:title} in the {2} and approach"
  - when: {count: 1, first: room}
    say: "look for anyone in the {1} and approach them"
  - when: {count: 1, first: place}
    say: "look for anyone at the {1} and approach them"
  - "look for a person in the {1} and approach"
announce:
  - when: {count: 4}
    say: "find a person wearing a {3} {4} {2:place}"
  - when: {count: 3}
    say: "find a {3} person {2:place}"
  - "find {1:person} {2:place}"
  - "find a person {1:place}"
staging:
  - when: {count: 1}
    person: man
    at: $1
  - when: {count: [3, 4]}
    person: man
    at: $2
  - when: {count: 2}
    person: $1
    at: $2
evaluation:
  skills: [navigate, find_people, navigate]
  presumes: person_found
