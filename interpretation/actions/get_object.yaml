# get_object: take an object (or find and follow a person) (thesis Appendix D.1).
name: get_object
from: thesis
roles: [take_object]
forms:
  - params: "[object, place]"
    meaning: >-
      find the object at the place, align, reach and grasp it; at a room (the command named no
      placement) it searches the room's placements one after the other, where the robot believed
      it and its category's usual place first
  - params: "[object]"
    meaning: "the object's place was not said: ask where it is, then as above"
  - params: "[category, place] / [category]"
    meaning: >-
      any object of the category (`snacks`, 2016 Category III; `drinks`, 2024): search the place
      (a room: its placements one after the other, the category's usual place first; no place:
      where its objects usually are, asking the operator when the robot knows nowhere), take the
      first one seen and say which ("I found the pringles"). That object is the plan's choice for
      the category word (userdata `chosen`): a later task naming the category
      (`put_object_in_location [bookcase, snacks]`, `handover_object [snacks]`,
      `deliver_in_position [snacks, current_loc]`) acts on it
  - params: "[person, place] / [person]"
    meaning: find that person and follow them (to the place, if given; else until they stop)
decomposition:
  - when: {first: person}      # find and follow (to the place, if given)
    subtasks:
      - [find-object-man, $1, $2]
  - when: {count: [1, 2], first: category}   # any object of it: the first one seen is taken
    requires: {free_hand: $1}
    subtasks:
      - [ask_for, $1, $2]        # only when no place is said and none is known for the category
      - [go_to, $1, $2]
      - [attend, $1]
      - [find-object, $1, $2]    # chooses the object (userdata `chosen`)
      - [say_found, $1]
      - [move manipulator, $1]
      - [grab manipulator, $1]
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
  - when: {first: category, second: room}
    say: "look for a {1} in the {2} and take the first I find"
  - when: {first: category}
    say: "look for a {1} on the {2} and take the first I find"
  - when: {first: category}
    say: "look for a {1} where they usually are (asking you if I do not know) and take the first I find"
  - when: {second: room}
    say: "look for the {1} on each placement of the {2} until I find it, and grasp it"
  - "find the {1} on the {2}, align with it and grasp it"
  - "ask where the {1} is, then find it and grasp it"
announce:
  - when: {first: category}
    say: "get a {1} {2:from}"
  - when: {first: category}
    say: "get a {1}"
  - "get the {1} {2:from}"
  - "get the {1}"
evaluation:
  skills: [find_objects, attend, move_arm, grasp]
  presumes: object_there
