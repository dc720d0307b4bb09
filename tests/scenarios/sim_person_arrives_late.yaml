# Anna is not in the kitchen until 60 sim seconds after staging: the first looks find nobody.
name: sim_person_arrives_late
arena: leipzig_2016
seed: 5
staging:
  robot: kitchen
  people: {anna: kitchen}
faults:
  person_absent_until: {anna: 60.0}
people:
  anna:
    question: What city is the capital of the Germany?
    answer: Berlin
