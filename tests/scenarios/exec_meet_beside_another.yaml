# A person to meet with someone else beside them (gpsr2024 goToLoc+meetName+guidePrsToBeacon):
# Ava stands 1 m from Emma in the bedroom. The robot approaches Ava at a spot nearer her than
# Emma, facing her, and the one it faces answers "What is your name?": Ava, not Emma (the
# approach 0.8 m towards where the robot had seen Ava from was nearer Emma, who answered, and
# the robot met Emma instead). The robot stands south-east of Ava, as in the evaluation.
name: exec_meet_beside_another
description: meet a person standing 1 m from another and take them to a beacon
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  - text: meet ava in the bedroom and take her to the cupboard
    stage: {reset: true, robot: "7.4,0.5,2.5", people: {ava: {at: "6.0,1.6", known: false}, emma: {at: "6.0,0.6"}}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      robot_says: [what is your name, nice to meet you, ava]
