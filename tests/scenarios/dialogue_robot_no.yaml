# "robot no", then a new command: the robot asks for the command again and does only the
# second one. While the spoken command runs, /gpsr/execute_command rejects a goal (the second
# command finds a person, so it runs long enough for the test to send one: a bare "go to the
# bedroom" could end before the test saw it start).
name: dialogue_robot_no
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose, people: {emma: bedroom}}
operator:
  commands: [go to the kitchen, find a person in the bedroom and say your name, that is all]
  rules:
    - {when_robot_says: "go to the kitchen.*is that right", reply: robot no, times: 1}
expect:
  ended_by: operator
  commands: [{text: find a person in the bedroom and say your name, outcome: succeeded}]
  events: [rejected, confirmed]
  robot_says: [go to the kitchen, Please give me your command again, find a person in the bedroom,
               My name is, I finished the command]
  operator_says: [go to the kitchen, robot no, find a person in the bedroom, robot yes]
  goal_rejected_while_executing: true

