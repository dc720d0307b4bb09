# A scripted operator: says "robot no" to the first confirmation, answers where the soup is,
# stays silent when asked to repeat, and gives one command when the robot is ready.
name: sim_operator_dialogue
arena: leipzig_2016
seed: 7
staging:
  robot: waiting_pose
operator:
  reply_delay: 0.5
  commands: [bring me the soup from the desk]
  rules:
    - {when_robot_says: "did you say", reply: "robot no", times: 1}
    - {when_robot_says: "where (can i|do i|should i) find the (?P<object>\\w+)", reply: "the {object} is on the desk"}
    - {when_robot_says: "repeat", silent: true}
