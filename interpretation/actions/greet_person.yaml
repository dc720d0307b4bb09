# greet_person: greet the person found before (2024 greetClothDscInRm, greetNameInRm).
name: greet_person
from: new
forms:
  - params: "[person]"
    meaning: >-
      NEW (2024): approach the person found before (`man`, or their name), say hello (by name
      when the robot recognised them) and introduce itself
decomposition:
  - when: {count: 1}
    requires: {person_found: true}
    subtasks:
      - [go_to_person, $1]
      - [greet, $1]
confirm:
  - when: {first_is: man}
    say: "greet them"
  - when: {first_is: man_call}
    say: "greet the calling person"
  - "greet {1:title}"
explain:
  - when: {first_is: man}
    say: "go to the person and greet them"
  - when: {first_is: man_call}
    say: "go to the person and greet them"
  - "go to {1:title} and greet them"
announce:
  - "greet {1:person}"
evaluation:
  skills: [navigate, say]
  presumes: person_before
  judge: said_hello
