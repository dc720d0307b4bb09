# Three failures to understand: the operator repeats the same unknown command (the default
# "please repeat" rule); the third time the robot drops it and asks for the next command.
name: dialogue_three_failures
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose}
operator:
  commands: [go to the garage, that is all]
expect:
  ended_by: operator
  commands: [{text: go to the garage, outcome: not_understood}]
  events: [not_understood, not_understood, not_understood]
  event_counts: {not_understood: 3, executing: 0}
  robot_says: [Please repeat the command, Please repeat the command, three times, I am ready for your command]
  operator_says: [go to the garage, go to the garage, go to the garage, that is all]
