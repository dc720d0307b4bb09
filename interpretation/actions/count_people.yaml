# count_people: count the people (who match a description) in a room and tell the operator
# (2024 countPrsInRoom, countClothPrsInRoom).
name: count_people
from: new
forms:
  - params: "[room] / [room, gesture] / [room, posture] / [room, colour, garment]"
    meaning: >-
      NEW (2024): go to the room, count the people in it (making the gesture, in the posture,
      wearing the clothes) from what the camera sees as the head looks round (with recovery on
      also from other views of the room that see whom the first look missed; a person two
      views show counts once), come back and tell the operator the number; without the
      count_people skill the task is skipped, announced, and never says a number it did not count
decomposition:
  - when: {count: [1, 2, 3]}
    requires: {skill: count_people}
    subtasks:
      - [go_to_place, $1]
      - [count-people, $1, $2, $3]
      - [go_to_place, current_loc]
      - [say_answer, count]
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
    say: "go to the {1}, count the people there, come back and tell you how many"
  - when: {count: 3}
    say: "go to the {1}, count the people wearing {2} {3}s there, come back and tell you how many"
  - "go to the {1}, count the people who are {2} there, come back and tell you how many"
announce:
  - when: {count: 1}
    say: "count the people {1:place}"
  - when: {count: 3}
    say: "count the people wearing {2} {3}s {1:place}"
  - "count the people who are {2} {1:place}"
evaluation:
  skills: [navigate, count_people, navigate, say]
  presumes: people_counted
  judge: said_people_count
