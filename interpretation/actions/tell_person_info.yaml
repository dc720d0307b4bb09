# tell_person_info: find the person at a place and tell their name, pose or gesture (2024
# tellPrsInfoInLoc, tellPrsInfoAtLocToPrsAtLoc).
name: tell_person_info
from: new
forms:
  - params: "[info, place]"
    meaning: >-
      NEW (2024): go to the place, find a person there and learn their `name` (recognised by
      face, else asked: "What is your name?", and their face remembered), `pose` or `gesture`
      (what the person search judged from the camera), come back and tell the operator; what
      was not seen or heard is not made up: the task fails, saying so
  - params: "[info, place, place2]"
    meaning: >-
      NEW (2024): as above, then find the person at place2, approach them and tell them
decomposition:
  # the name: by face, else asked (the face remembered); the person is approached to be asked
  - when: {count: 2, first_is: name}
    subtasks:
      - [go_to_place, $2]
      - [find-object, man, $2]
      - [go_to_person, man]
      - [ask_name, $2]
      - [go_to_place, current_loc]
      - [say_answer, $1]
  - when: {count: 3, first_is: name}
    subtasks:
      - [go_to_place, $2]
      - [find-object, man, $2]
      - [go_to_person, man]
      - [ask_name, $2]
      - [go_to_place, $3]
      - [find-object, man, $3]
      - [go_to_person, man]
      - [say_answer, $1]
  - when: {count: 2}                       # pose, gesture
    subtasks:
      - [go_to_place, $2]
      - [find-object, man, $2]
      - [learn_person_info, $1, $2]
      - [go_to_place, current_loc]
      - [say_answer, $1]
  - when: {count: 3}
    subtasks:
      - [go_to_place, $2]
      - [find-object, man, $2]
      - [learn_person_info, $1, $2]
      - [go_to_place, $3]
      - [find-object, man, $3]
      - [go_to_person, man]
      - [say_answer, $1]
confirm:
  - when: {count: 3}
    say: "tell the {1} of the person {2:place} to the person {3:place}"
  - "tell you the {1} of the person {2:place}"
explain:
  - when: {count: 3}
    say: "go to the {2}, learn the {1} of the person there, then go to the {3} and tell the person there"
  - "go to the {2}, learn the {1} of the person there, come back and tell you"
announce:
  - when: {count: 3}
    say: "tell the {1} of the person {2:place} to the person {3:place}"
  - "tell the {1} of the person {2:place}"
staging:
  - when: {count: [2, 3]}
    person: man
    at: $2
evaluation:
  skills: [navigate, find_people, navigate, say]
  presumes: person_asked_about
  judge: said_person_info
