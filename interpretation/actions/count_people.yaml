# count_people: count the people (who match a description) in a room and tell the operator
# (2024 countPrsInRoom, countClothPrsInRoom).
name: count_people
from: new
forms:
  - params: "[room] / [room, gesture] / [room, posture] / [room, colour, garment]"
    meaning: >-
      NEW (2024): count the people in the room (making the gesture, in the posture, wearing the
      clothes) and tell the operator. The robot has no counting skill yet: the task is skipped,
      announced ("I cannot count the people who are sitting in the kitchen yet: I have no
      skill to count people"); it never says a number it did not count
decomposition:
  # with the skill, it goes and looks, then counts (its subtask comes with the skill)
  - when: {count: [1, 2, 3]}
    requires: {skill: count_people}
    subtasks:
      - [go_to_place, $1]
confirm:
  - when: {count: 1}
    say: "count the people {1:place}"
  - when: {count: 3}
    say: "count the people wearing {2} {3}s {1:place}"
  - when: {count: 2, second: posture}
    say: "count the {2} people {1:place}"
  - when: {count: 2}
    say: "count the people {2} {1:place}"
explain:
  - when: {count: 1}
    say: "tell you that I cannot count the people in the {1} yet"
  - when: {count: 3}
    say: "tell you that I cannot count the people wearing {2} {3}s in the {1} yet"
  - "tell you that I cannot count the people who are {2} in the {1} yet"
announce:
  - when: {count: 1}
    say: "count the people {1:place}"
  - when: {count: 3}
    say: "count the people wearing {2} {3}s {1:place}"
  - "count the people who are {2} {1:place}"
evaluation:
  skills: [navigate, find_people, count_people, say]
