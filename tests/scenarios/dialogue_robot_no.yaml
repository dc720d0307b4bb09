# "robot no", then a new command: the robot asks for the command again and does only the
# second one. While the spoken command runs, /gpsr/execute_command rejects a goal.
name: dialogue_robot_no
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose}
operator:
  commands: [go to the kitchen, go to the bedroom, that is all]
  rules:
    - {when_robot_says: "go to the kitchen.*is that right", reply: robot no, times: 1}
expect:
  ended_by: operator
  commands: [{text: go to the bedroom, outcome: succeeded}]
  events: [rejected, confirmed]
  robot_says: [go to the kitchen, Please give me your command again, go to the bedroom, I finished the command]
  operator_says: [go to the kitchen, robot no, go to the bedroom, robot yes]
  goal_rejected_while_executing: true

