# get_object: take an object (or find and follow a person) (thesis Appendix D.1).
name: get_object
from: thesis
roles: [take_object]
forms:
  - params: "[object, place]"
    meaning: find the object at the place, align, reach and grasp it
  - params: "[object]"
    meaning: "the object's place was not said: ask where it is, then as above"
  - params: "[category, place] / [category]"
    meaning: >-
      NEW (2024): any object of the category (`drinks`). Not done yet: the robot's find and grasp
      take a named object only, so with a category the task fails, announced
  - params: "[person, place] / [person]"
    meaning: find that person and follow them (to the place, if given; else until they stop)
decomposition:
  - when: {first: person}      # find and follow (to the place, if given)
    subtasks:
      - [find-object-man, $1, $2]
  - when: {count: [1, 2]}      # the second param, when given, is the place (already believed)
    done_if: {holding: $1, message: "I already have the {1}"}
    requires: {free_hand: $1}  # one of the robot's two hands must be free to take it
    subtasks:
      - [ask_for, $1]
      - [go_to, $1]
      - [attend, $1]
      - [find-object, $1]
      - [move manipulator, $1]
      - [grab manipulator, $1]
confirm:
  - when: {first: person}
    say: "follow {1:person} to the {2}"
  - when: {first: person}
    say: "follow {1:person}"
  - when: {first: category}
    say: "get one of the {1} {2:from}"
    names_object: 1
  - when: {first: category}
    say: "get one of the {1}"
    names_object: 1
  - say: "get the {1} {2:from}"
    names_object: 1
  - say: "get the {1}"
    names_object: 1
explain:
  - "find the {1} on the {2}, align with it and grasp it"
  - "ask where the {1} is, then find it and grasp it"
announce:
  - "get the {1} {2:from}"
  - "get the {1}"
evaluation:
  skills: [find_objects, attend, move_arm, grasp]
