# meet_person: go to a place and meet a named person there (2024 meetName, meetPrsAtBeac,
# meetNameAtLocThenFindInRm).
name: meet_person
from: new
forms:
  - params: "[person, place]"
    meaning: >-
      NEW (2024): go to the place, find the person there (by face when the robot knows them,
      else anyone there), approach them, ask their name and, when it is the one named, remember
      their face under it (the learn_person skill), so that later tasks recognise them
decomposition:
  - when: {count: 2}
    subtasks:
      - [go_to_place, $2]
      - [find-to-meet, $1, $2]
      - [go_to_person, man]              # the one found: by name, or a track id
      - [get_to_know, $1]
confirm:
  - "meet {1:title} {2:place}"
explain:
  - "look for {1:title} in the {2}, ask their name and remember their face"
announce:
  - "meet {1:person} {2:place}"
staging:
  - when: {count: 2}
    person: $1
    at: $2
evaluation:
  skills: [navigate, find_people, navigate, say, listen, learn_person]
  presumes: person_met
