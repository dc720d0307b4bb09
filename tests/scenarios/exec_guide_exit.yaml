# "Guide him to the exit" (RoboCup 2016 GPSR Category II): the task's place is the word `exit`,
# the way out of the home; the robot leads the person to the arena's entrance door.
name: exec_guide_exit
description: guide a person found at a beacon to the exit (the entrance door)
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  people: {noah: sink}

commands:
  - text: locate Noah in the sink, and escort him to the exit
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      robot_says: ["please follow me to the entrance"]
      truth: {robot: {room: corridor}}
