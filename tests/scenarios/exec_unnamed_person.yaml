# An unnamed person (RoboCup 2016 GPSR Category III): "a person" is anyone found there but the
# operator. The robot finds Emma in the bedroom (at the bed, a beacon: in its room), goes to
# her, and answers the question she asks.
name: exec_unnamed_person
description: find a person in a room or at a beacon and answer their question
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  people: {emma: bedroom}
people:
  emma:
    question: Who is the inventor of the Python programming language?
    answer: Guido van Rossum

commands:
  - text: find a person in the bedroom and answer a question
    stage: {robot: waiting_pose, people: {emma: bedroom}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      robot_says: [i am ready for your question, guido van rossum]
      truth: {robot: {room: bedroom}}
  - text: find a person in the bed and answer a question
    stage: {robot: waiting_pose, people: {emma: bedroom}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      robot_says: [guido van rossum]
      truth: {robot: {room: bedroom}}
