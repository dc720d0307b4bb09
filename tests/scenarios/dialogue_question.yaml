# A question in the middle of a session: between two commands the operator asks where the
# coke is and what time it is; the answers come from the robot's beliefs (it saw the coke
# while fetching it) and its clock, and the session goes on with the next command.
name: dialogue_question
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose, objects: {coke: kitchen_table}}
operator:
  commands: [go to the kitchen and look for the coke, where is the coke, what is your name, go to the kitchen, that is all]
expect:
  ended_by: operator
  commands: [{outcome: succeeded}, {text: go to the kitchen, outcome: succeeded}]
  events: [answer, answer]
  robot_says: [coke, My name is Justina, go to the kitchen, I finished the command]
  operator_says: [where is the coke, what is your name, go to the kitchen]
  truth: {robot_holding: coke}
