# A room instead of a placement (RoboCup 2016 GPSR Category III). As a source ("from the
# kitchen"), the robot searches the room's placements in turn: where it believed the coke
# (the kitchen table), where drinks usually are (the bookcase), then the others, until it
# sees it. As a destination ("in the kitchen"), it puts the object on a placement of the room
# it chooses (where the object's category usually is, else the room's first by name), and
# says which.
name: exec_room_placement
description: take an object from a room, and put objects in a room
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  - text: take the coke from the kitchen and bring it to me
    stage: {robot: waiting_pose, objects: {coke: sink}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded, succeeded]
      # kitchen table, bookcase, bar, cupboard: not there; the sink: there
      attempts: {find_objects: [NOT_FOUND, NOT_FOUND, NOT_FOUND, NOT_FOUND, OK]}
      truth: {coke: {held_by: operator}}
  # drinks usually stand on the bookcase, which is in the kitchen
  - text: put the coke in the kitchen
    stage: {robot: waiting_pose, objects: {coke: kitchen_table}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      robot_says: [i put the coke on the bookcase]
      truth: {coke: {location: bookcase, held_by: ""}, robot_holding: ""}
  # toiletries have no placement in the kitchen: the room's first placement by name
  - text: put the soap in the kitchen
    stage: {robot: waiting_pose, objects: {soap: living_shelf}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      robot_says: [i put the soap on the bar]
      truth: {soap: {location: bar, held_by: ""}, robot_holding: ""}
