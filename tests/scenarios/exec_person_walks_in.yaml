# Nobody in the kitchen until the fourth look: Anna walks in while the robot turns its head
# and moves; the last attempt of the budget finds her and the question is answered.
name: exec_person_walks_in
arena: leipzig_2016
seed: 5
profile: ideal
staging:
  robot: kitchen
  people: {anna: kitchen}
faults:
  person_absent_until: {anna: 6.0}
people:
  anna:
    question: What city is the capital of the Germany?
    answer: Berlin
known_issue: arrival time is counted from staging at simulator start, not from the command; the story needs a stage at command time tuned to the fourth look
commands:
  - text: find a person in the kitchen and answer a question
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
