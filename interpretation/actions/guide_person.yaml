# guide_person: lead the person found before to a place (2024 guidePrsToBeacon,
# guideNameFromBeacToBeac, guidePrsFromBeacToBeac, guideClothPrsFromBeacToBeac).
name: guide_person
from: new
forms:
  - params: "[person, place]"
    meaning: >-
      NEW (2024): approach the person found before (`man`, or their name), ask them to follow,
      and lead them to the place (the guide_person skill checks that they keep up; with
      recovery on, a person who stops or falls behind is gone back to and asked to come along
      again, within the attempts); the place
      `room` is the room the operator named when `ask_operator [room]` asked
decomposition:
  - when: {count: 2}
    requires: {person_found: true}
    subtasks:
      - [go_to_person, $1]
      - [guide, $1, $2]
confirm:
  - when: {first_is: man}
    say: "guide them to the {2}"
  - when: {first_is: man_call}
    say: "guide the calling person to the {2}"
  - "guide {1:title} to the {2}"
explain:
  - when: {first_is: man, second: marker}
    say: "ask the person to follow me to the {2} you name"
  - when: {first_is: man_call, second: marker}
    say: "ask the person to follow me to the {2} you name"
  - when: {second: marker}
    say: "ask {1:title} to follow me to the {2} you name"
  - when: {first_is: man}
    say: "ask the person to follow me to the {2}"
  - when: {first_is: man_call}
    say: "ask the person to follow me to the {2}"
  - "ask {1:title} to follow me to the {2}"
announce:
  - "guide {1:person} to the {2}"
evaluation:
  skills: [navigate, say, guide_person]
  presumes: person_before
  judge: person_guided
