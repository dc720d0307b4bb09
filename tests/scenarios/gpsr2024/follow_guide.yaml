# The 2024-2026 commands that follow or guide a person: by name, by gesture, posture or
# clothes, from a placement to a room or placement. The truth checks that the right person
# ended up where asked (and the robot with them), not only that the executor says so.
name: gpsr2024_follow_guide
description: the 2024-2026 command set's follow and guide structures, checked against the truth
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  # followNameFromBeacToRoom: Anna walks from the kitchen table to the living room
  - text: follow anna from the kitchen table to the living room
    stage: {reset: true, robot: waiting_pose, people: {anna: kitchen_table}}
    expect:
      outcome: succeeded
      truth: {anna: {room: living_room}, robot: {room: living_room}}
  # guideNameFromBeacToBeac: Alfred from the desk to the kitchen
  - text: guide alfred from the desk to the kitchen
    stage: {reset: true, robot: waiting_pose, people: {alfred: desk}}
    expect:
      outcome: succeeded
      truth: {alfred: {room: kitchen}, robot: {room: kitchen}}
  # guidePrsFromBeacToBeac: the waving person at the tv stand (Noah) to the bedroom
  - text: escort the waving person from the tv stand to the bedroom
    stage: {reset: true, robot: waiting_pose, people: {william: absent, noah: {at: tv_stand, gesture: waving}}}
    expect:
      outcome: succeeded
      truth: {noah: {room: bedroom}, robot: {room: bedroom}}
  # guideClothPrsFromBeacToBeac: James in his white t-shirt at the bathroom shelf, not Ethan in
  # a black sweater by the door (out of the way: the bathroom is narrow), to the office
  - text: lead the person wearing a white t shirt from the bathroom shelf to the office
    stage: {reset: true, robot: waiting_pose, people: {james: bathroom_shelf, ethan: "5.1,2.4,3.1416"}}
    expect:
      outcome: succeeded
      truth: {james: {room: office}, ethan: {room: bathroom}, robot: {room: office}}
  # followPrsAtLoc: Jacob raises his right arm in the bedroom; Emma there does not
  - text: follow the person raising their right arm in the bedroom
    stage: {reset: true, robot: waiting_pose, people: {emma: bedroom, jacob: {at: bedroom, gesture: raising right arm}}}
    expect:
      outcome: succeeded
      truth: {robot: {room: bedroom}}
  # findPrsInRoom + followPrsToRoom: Madison points to the left in the living room; she walks
  # to the kitchen and the robot follows
  - text: find a person pointing to the left in the living room and follow them to the kitchen
    stage: {reset: true, robot: waiting_pose, people: {william: absent, madison: {at: living_room, gesture: pointing left}}}
    expect:
      outcome: succeeded
      truth: {madison: {room: kitchen}, noah: {room: living_room}, robot: {room: kitchen}}
  # findPrsInRoom + guidePrsToBeacon: the waving person in the living room (Noah) to the desk
  - text: find a waving person in the living room and lead them to the desk
    stage: {reset: true, robot: waiting_pose, people: {william: absent, noah: {at: living_room, gesture: waving}}}
    expect:
      outcome: succeeded
      truth: {noah: {room: office}, robot: {room: office}}
  # meetPrsAtBeac + followPrs: Emma is met in the bedroom and followed (she walks nowhere: the
  # robot stays with her there)
  - text: meet emma in the bedroom and follow them
    stage: {reset: true, robot: waiting_pose, people: {emma: {at: bedroom, known: false}}}
    expect:
      outcome: succeeded
      robot_says: [what is your name, nice to meet you, emma]
      truth: {emma: {room: bedroom}, robot: {room: bedroom}}
