# follow_person: follow the person found before (2024 followPrs, followPrsToRoom,
# followNameFromBeacToRoom, followPrsAtLoc).
name: follow_person
from: new
forms:
  - params: "[person] / [person, place]"
    meaning: >-
      NEW (2024): follow the person found before (`man`, or their name) until they stop, or to
      the place (its room; `room`: the room the operator named, `ask_operator [room]`). As the
      thesis follows with `get_object [person, place?]`: find them in the room the robot is in,
      approach them, follow
decomposition:
  - when: {count: [1, 2]}
    requires: {person_found: true}
    subtasks:
      - [find-object-man, $1, $2]
confirm:
  - when: {count: 2, first_is: man}
    say: "follow them to the {2}"
  - when: {first_is: man}
    say: "follow them"
  - when: {count: 2, first_is: man_call}
    say: "follow the calling person to the {2}"
  - when: {first_is: man_call}
    say: "follow the calling person"
  - "follow {1:title} to the {2}"
  - "follow {1:title}"
explain:
  - when: {first_is: man, second: marker}
    say: "follow the person to the {2} you name"
  - when: {first_is: man_call, second: marker}
    say: "follow the person to the {2} you name"
  - when: {second: marker}
    say: "follow {1:title} to the {2} you name"
  - when: {first_is: man}
    say: "follow the person to the {2}"
  - when: {first_is: man}
    say: "follow the person until they stop"
  - when: {first_is: man_call}
    say: "follow the person to the {2}"
  - when: {first_is: man_call}
    say: "follow the person until they stop"
  - "follow {1:title} to the {2}"
  - "follow {1:title} until they stop"
announce:
  - "follow {1:person} to the {2}"
  - "follow {1:person}"
evaluation:
  skills: [find_people, navigate, follow_person]
  presumes: person_before
  judge: person_followed
