# "Give it to Noah at the sink, and follow him" (RoboCup 2016 GPSR Category II): "him" is the
# person the robot just handed the object to; it follows him from where it stands.
name: exec_handover_then_follow
description: hand an object to a person, then follow that person
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table}
  people: {noah: sink}

commands:
  - text: take the coke from the kitchen table, give it to Noah in the sink, and follow him
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded, succeeded, succeeded]
