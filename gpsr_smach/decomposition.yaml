# How each high-level task (action_type) decomposes into subtasks: the thesis's
# decompositions (its Appendix D.1 and figure 4-2), with the fixes the issue asks for,
# plus the action types the interpretation package added (interpretation/ACTION_TYPES.md).
#
# For each action_type, the first variant whose `when` matches the task's params is used:
#   count: N or [N, M]      how many params
#   first: KIND             the kind of the first param: person (an arena person, man,
#                           man_call, person, operator), object, place (room, placement,
#                           beacon, door), current_loc, other
# Subtask args: $1, $2 ... are the task's params (a missing one is null); other words are
# literals. `only_if: receives` keeps a subtask only when a later task of the plan hands
# something over (the person to receive it must be approached).
# `requires` are preconditions checked when the task starts; unmet, the task is skipped
# with an announcement: holding: $N (the robot holds that object), person_found (a person
# was found by an earlier task of the plan).
#
# Subtask names are the thesis's (see the seed file); `update_belief` (new) records what
# the command says about an object's place before the robot goes there.

find_person_in_room:
  - when: {count: 1}
    subtasks:
      - [go_to_place, $1]
      - [find-object, person, $1]
      - [go_to_person, person]
  - when: {count: 2}
    subtasks:
      - [go_to_place, $2]
      - [find-object, $1, $2]
      # the thesis stops here; a person who is to receive something must be approached
      - {subtask: [go_to_person, $1], only_if: receives}

wait_for_user_instruction:
  - when: {count: [0, 1]}
    subtasks:
      - [user_instruction, $1]

update_object_location:
  - when: {count: 2, first: person}
    subtasks:
      - [go_to_place, $2]
  - when: {count: 2}
    subtasks:
      - [update_belief, $1, $2]
      - [go_to_place, $2]

get_object:
  - when: {first: person}      # find and follow (to the place, if given)
    subtasks:
      - [find-object-man, $1, $2]
  - when: {count: [1, 2]}      # the second param, when given, is the place (already believed)
    subtasks:
      - [ask_for, $1]
      - [go_to, $1]
      - [attend, $1]
      - [find-object, $1]
      - [move manipulator, $1]
      - [grab manipulator, $1]

put_object_in_location:
  - when: {count: 2}
    requires: {holding: $2}
    subtasks:
      - [go_to_placement, $1]
      - [attend, $1]
      - [move manipulator, place, $1]
      - [drop manipulator, $2, $1]

save_position:
  - when: {count: [0, 1]}
    subtasks:
      - [go_to_place, current_loc]

deliver_in_position:
  - when: {count: [1, 2]}
    requires: {holding: $1}
    subtasks:
      - [go_to_placement, current_loc]
      # the thesis attends the furniture here; at the command position there is none:
      # the object goes to the operator's hand
      - [move manipulator, operator]
      - [drop manipulator, $1, operator]

handover_object:
  - when: {count: 1}
    requires: {holding: $1, person_found: true}
    subtasks:
      - [move manipulator, person]
      - [drop manipulator, $1, person]

go_to_location:                 # new in the interpretation package (2016 Category I)
  - when: {count: 1}
    subtasks:
      - [go_to_place, $1]
