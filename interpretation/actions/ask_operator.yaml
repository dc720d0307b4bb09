# ask_operator: a word the command left open (a marker: "guide Noah from the kitchen to the
# room") is asked before anything else (RoboCup 2016 GPSR Category III, "missing information").
name: ask_operator
from: new
forms:
  - params: "[marker]"
    meaning: >-
      NEW (2016 Category III): the command left something open and said `room` instead of a
      room's name; always the first task. Before anything else the robot asks the operator
      which one they mean, naming what for ("You asked me to guide Noah to the room. Which room
      do you mean?"), listens (asking again when the answer names no room of the arena), and
      keeps the room heard (userdata `told`: room -> bedroom). A later task whose param is `room`
      (`guide_person`, `go_to_location`, `find_person_in_room`, `follow_person`) goes there;
      with no answer the ask fails and those tasks are skipped, saying why ("I do not know
      which room you mean")
decomposition:
  - when: {count: 1, first: marker}
    subtasks:
      - [ask_which, $1]
confirm:
  - "ask you which {1} you mean"
explain:
  - "ask you which {1} you mean before I start"
announce:
  - "ask you which {1} you mean"
evaluation:
  skills: [say, listen, say]
