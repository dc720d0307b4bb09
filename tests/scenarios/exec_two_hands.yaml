# Two hands, as the thesis robot Justina had: a Category I command that takes two objects
# carries one in each hand (the right first). Before, the second grasp failed "I could not
# take the tray: I already hold the soap" (9 of 100 commands of an evaluation). A plan whose
# third take finds both hands full skips that task before trying, with the reason.
name: exec_two_hands
description: two objects, one in each hand; a third take is refused
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  # the evaluation's command: both objects end up in the robot's hands
  - text: get the soap from the desk, pick up the tray from the tv stand, and locate Daniel in the dining table
    stage: {robot: waiting_pose, objects: {soap: desk, tray: tv_stand}, people: {daniel: dining_table}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded, succeeded, succeeded]
      attempts: {grasp: [OK, OK]}
      truth:
        robot_holding: [soap, tray]
        robot: {held_right: soap, held_left: tray}
        soap: {held_by: robot, hand: right}
        tray: {held_by: robot, hand: left}
  # two taken, the second put down: the robot says which hand let go
  - text: get the soap from the desk, take the tray from the tv stand and put it on the dining table
    stage: {robot: waiting_pose, objects: {soap: desk, tray: tv_stand}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded, succeeded, succeeded]
      robot_says: [i put the tray down with my left hand]
      truth:
        tray: {location: dining_table, held_by: "", hand: ""}
        robot_holding: soap
        robot: {held_right: soap, held_left: ""}
  # ... and the one still held is handed over where the next command is given
  - text: give me the soap
    stage: {reset: false, robot: waiting_pose, objects: {soap: robot}}
    keep_beliefs: true              # the executor still believes it holds the soap
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded]
      reasons: [OK]
      attempts: {grasp: [], release: [OK]}
      truth: {soap: {held_by: operator}, robot_holding: ""}
  # a third take finds both hands full: refused before it starts (no third grasp)
  - text: get the soap from the desk, pick up the tray from the tv stand, and take the coke from the kitchen table
    stage: {robot: waiting_pose, objects: {soap: desk, tray: tv_stand, coke: kitchen_table}}
    expect:
      outcome: failed
      tasks: [succeeded, succeeded, succeeded, succeeded, succeeded, skipped]
      reasons: [null, null, null, null, null, INVALID_GOAL]
      attempts: {grasp: [OK, OK]}
      robot_says: [i cannot get the coke from the kitchen table because my hands are full, i hold the soap and the tray]
      truth:
        robot_holding: [soap, tray]
        coke: {location: kitchen_table, held_by: ""}
