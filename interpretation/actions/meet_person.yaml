# meet_person: go to a place and meet a named person there (2024 meetName, meetPrsAtBeac,
# meetNameAtLocThenFindInRm).
name: meet_person
from: new
forms:
  - params: "[person, place]"
    meaning: >-
      NEW (2024): go to the place, find that named person there and approach them, as
      `find_person_in_room [person, place]` does. Getting to know them (learning a new face,
      asking the name of someone it does not know) needs skills the robot does not have yet:
      it finds people it already knows by face
decomposition:
  - when: {count: 2}
    subtasks:
      - [go_to_place, $2]
      - [find-object, $1, $2]
      - [go_to_person, $1]
confirm:
  - "meet {1:title} {2:place}"
explain:
  - "look for {1:title} in the {2} and approach them"
announce:
  - "meet {1:person} {2:place}"
staging:
  - when: {count: 2}
    person: $1
    at: $2
evaluation:
  skills: [navigate, find_people, navigate]
