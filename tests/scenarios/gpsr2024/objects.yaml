# The 2024-2026 object commands (RoboCup@Home GPSR, the official generator's wording): take an
# object from a placement or find it in a room, then bring it to the operator, put it on
# another placement, throw it in the trash or hand it to a person described or named. Each
# command is staged from the arena's start; the truth checks where the object ended up.
name: gpsr2024_objects
description: the 2024-2026 command set's fetch-and-deliver structures, checked against the truth
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  # takeObjFromPlcmt + deliverObjToMe: the coke ends in the operator's hand
  - text: take a coke from the kitchen table and bring it to me
    stage: {reset: true, robot: waiting_pose, objects: {coke: kitchen_table}}
    expect:
      outcome: succeeded
      truth: {coke: {held_by: operator}, robot_holding: ""}
  # takeObjFromPlcmt + putObjInTrash: the soap goes from the living shelf into the trash bin
  - text: get a soap from the living shelf and throw it in the trash
    stage: {reset: true, robot: waiting_pose, objects: {soap: living_shelf}}
    expect:
      outcome: succeeded
      truth: {soap: {location: trash_bin, held_by: ""}, robot_holding: ""}
  # findObjInRoom + takeObj + deliverObjToPrsInRoom: of the two people in the kitchen only
  # Angel sits; the sponge is hers, not Anna's
  - text: find a sponge in the bedroom then take it and deliver it to the sitting person in the kitchen
    stage: {reset: true, robot: waiting_pose, objects: {sponge: bedside},
            people: {anna: kitchen, angel: {at: kitchen, posture: sitting}}}
    expect:
      outcome: succeeded
      truth: {sponge: {held_by: angel}, robot_holding: ""}
  # findObjInRoom + takeObj + deliverObjToNameAtBeac: the coke goes to Emma in the bedroom
  - text: locate a coke in the kitchen then get it and give it to emma in the bedroom
    stage: {reset: true, robot: waiting_pose, objects: {coke: kitchen_table}, people: {emma: bedroom}}
    expect:
      outcome: succeeded
      truth: {coke: {held_by: emma}, robot_holding: ""}
  # bringMeObjFromPlcmt: the soup from the desk to the operator
  - text: bring me a soup from the desk
    stage: {reset: true, robot: waiting_pose, objects: {soup: desk}}
    expect:
      outcome: succeeded
      truth: {soup: {held_by: operator}, robot_holding: ""}
  # goToLoc + findObj + takeObj + placeObjOnPlcmt: a drink in the kitchen, where the coke is
  # the only one (the bookcase's drinks are away), put on the desk
  - text: go to the kitchen then find a drink and take it and put it on the desk
    stage: {reset: true, robot: waiting_pose, objects: {coke: kitchen_table, tea: absent, beer: absent,
                                                        coconut_milk: absent}}
    expect:
      outcome: succeeded
      truth: {coke: {location: desk, held_by: ""}, robot_holding: ""}
