# People described from what the camera sees (2024 tellPrsInfoInLoc, meetName): the pose of
# the person at a placement is judged from the rendered body, never from the staged label; the
# name of a person the robot does not know by face is asked (and their face remembered); a
# person to meet whom the robot does not know by face is found as a face it does not
# recognise, asked their name, and remembered.
name: exec_describe_people
description: tell the pose of the person at a placement; meet a person the robot does not know
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
people:
  anna:
    question: Who is the inventor of the Python programming language?
    answer: Guido van Rossum

commands:
  - text: tell me the pose of the person at the desk
    stage: {reset: true, robot: waiting_pose, people: {alfred: {at: desk, posture: sitting}}}
    expect:
      outcome: succeeded
      tasks: [succeeded]
      robot_says: [the person at the desk is sitting]
  - text: tell me the name of the person at the desk
    stage: {reset: true, robot: waiting_pose, people: {alfred: {at: desk, known: false}}}
    expect:
      outcome: succeeded
      tasks: [succeeded]
      robot_says: [what is your name, the person at the desk is alfred]
  - text: meet anna in the kitchen and answer her question
    stage: {reset: true, robot: waiting_pose, people: {anna: {at: kitchen, known: false}}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      robot_says: [what is your name, nice to meet you, anna, guido van rossum]
