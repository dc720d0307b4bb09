# An unintelligible command, then a repeat: the robot says what it did not understand and
# asks to repeat; the operator says it properly the second time.
name: dialogue_repeat
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose}
operator:
  commands: [go to the garage, that is all]
  rules:
    - {when_robot_says: "please repeat", reply: go to the kitchen, times: 1}
expect:
  ended_by: operator
  commands: [{text: go to the kitchen, outcome: succeeded}]
  events: [not_understood, confirmed]
  robot_says: [garage, Please repeat the command, go to the kitchen, I finished the command]
  operator_says: [go to the garage, go to the kitchen]

