# The same story as exec_person_walks_in with every recovery behaviour off (recovery:=false):
# one look, nobody there, the task fails: the retries from other viewpoints are what find Anna.
name: exec_person_walks_in_no_recovery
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
executor: {recovery: false}
commands:
  - text: find a person in the kitchen and answer a question
    expect:
      outcome: failed
      tasks: [failed, skipped]
      reasons: [NOT_FOUND]
      attempts: {find_people: [NOT_FOUND]}
