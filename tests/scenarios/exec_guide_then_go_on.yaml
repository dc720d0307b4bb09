# A guided person who stopped behind the robot in a doorway steps into the room, out of the
# way (RoboCup 2016 GPSR Category II chains a guide with more tasks): after guiding Madison to
# the bedroom the robot can leave it again, and after guiding her to the exit it goes on.
name: exec_guide_then_go_on
description: guide a person into a room, then go on with the next task
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  people: {madison: desk}

commands:
  - text: guide madison from the desk to the bedroom, and go to the kitchen table
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded]
      truth: {madison: {room: bedroom}, robot: {room: kitchen}}
  - text: guide madison from the desk to the exit, and go to the bathroom shelf
    stage: {robot: waiting_pose, people: {madison: desk}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded]
      truth: {robot: {room: bathroom}}
