# The plan explained before confirming: asked "explain the plan" instead of yes/no, the robot
# says its plan step by step, asks again, and runs it on "robot yes".
name: dialogue_explain
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose, objects: {coke: desk}}
operator:
  commands: [grasp the coke from the desk and take it to me, that is all]
  rules:
    - {when_robot_says: "you want me to", reply: explain the plan, times: 1}
expect:
  ended_by: operator
  commands: [{text: grasp the coke from the desk and take it to me, outcome: succeeded}]
  events: [plan, explain, confirmed, summary]
  robot_says: [My plan has 4 steps, step 1, I will go to the desk, Shall I do it, I finished the command]
  operator_says: [explain the plan, robot yes]
  truth: {coke: {held_by: operator}}
