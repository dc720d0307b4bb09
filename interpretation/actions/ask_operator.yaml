# ask_operator: before it starts, ask the operator what the command left unsaid (2016
# Category III "guide him to the room": which room). DRAFT: the executor side is in progress.
name: ask_operator
from: new
forms:
  - params: "[room]"
    meaning: >-
      NEW (2016 Category III): the command said "the room" without naming it: before anything
      else ask the operator which room; the later tasks' `room` is that room
decomposition:
  - when: {count: 1}
    subtasks: []
confirm:
  - "ask you which room you mean"
explain:
  - "ask you which room you mean"
evaluation:
  skills: []
