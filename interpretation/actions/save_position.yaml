# save_position: go back to where the command was given (thesis Appendix D.1).
name: save_position
from: thesis
forms:
  - params: "[current_loc]"
    meaning: go back to where the command was given (the operator)
decomposition:
  - when: {count: [0, 1]}
    subtasks:
      - [go_to_place, current_loc]
confirm:
  # with the deliver_in_position that follows it, one phrase says both
  - when: {next: deliver_in_position}
    say: "bring {next.1:thing} to you"
  - "remember where you are"
explain:
  - "come back to where you gave me the command"
evaluation:
  skills: [navigate]
