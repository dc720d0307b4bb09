# Nobody in the kitchen until the fourth look (thesis 5.2): the robot looks around, turns its
# head to one side, to the other, walks further into the room; Anna walks in through the
# dining arch after the third look, and the last attempt of the budget (4) finds her. She asks
# her question and the robot answers.
name: exec_person_walks_in
arena: leipzig_2016
seed: 5
profile: ideal
staging:
  robot: kitchen
  people: {anna: kitchen}
faults:
  person_absent_until: {anna: {looks: 3, enters_from: dining_arch}}
people:
  anna:
    question: What city is the capital of the Germany?
    answer: Berlin
commands:
  - text: find a person in the kitchen and answer a question
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      attempts: {find_people: [NOT_FOUND, NOT_FOUND, NOT_FOUND, OK]}
      robot_says: [berlin]
