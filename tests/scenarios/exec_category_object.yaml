# A category instead of an object (RoboCup 2016 GPSR Category III): "a snacks" is any snack.
# The robot searches the room's placements one after the other, the snacks' usual place (the
# desk) first, takes the first one it sees, says which, and the later task acts on that one.
name: exec_category_object
description: find a snacks in a room, take the first one seen, deliver it or put it down
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  # no snack on the desk: the search goes on to the drawer, where the pringles are
  - text: find a snacks in the office and bring it to me
    stage: {robot: waiting_pose, objects: {chips: absent, pretzels: absent, pringles: drawer}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded, succeeded]
      attempts: {find_objects: [NOT_FOUND, OK], grasp: [OK]}
      robot_says: [i found the pringles]
      truth: {pringles: {held_by: operator}, robot_holding: ""}
  # the kitchen's placements in turn (the snacks usually stand in the office): the chips on
  # the bar are the first seen, and they go on the bookcase
  - text: find a snacks in the kitchen and put it on the bookcase
    stage: {robot: waiting_pose, objects: {chips: bar, pretzels: absent, pringles: absent}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded]
      robot_says: [i found the chips]
      truth: {chips: {location: bookcase, held_by: ""}, robot_holding: ""}
