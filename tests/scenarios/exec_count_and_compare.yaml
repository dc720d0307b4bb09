# Counting and comparing from what the camera sees (2024 countObjOnPlcmt, tellObjPropOnPlcmt):
# the robot goes to the bookcase, its head looks along the top, every drink seen counts once,
# it comes back and tells the number; the heaviest is judged from the arena's masses of the
# objects it saw there (tea 0.1 kg, coke 0.35, coconut milk 0.4, beer 0.5).
name: exec_count_and_compare
description: count the drinks on a placement and tell which object there is the heaviest
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  - text: tell me how many drinks there are on the bookcase
    stage: {reset: true, robot: waiting_pose, objects: {coke: bookcase}}
    expect:
      outcome: succeeded
      tasks: [succeeded]
      robot_says: [i counted 4 drinks on the bookcase]
      truth: {robot: {room: living_room}}
  - text: tell me what is the heaviest object on the bookcase
    stage: {reset: true, robot: waiting_pose}
    expect:
      outcome: succeeded
      tasks: [succeeded]
      robot_says: [the heaviest object i saw on the bookcase is the beer]
