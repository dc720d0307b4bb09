# A belief check that holds: the robot gave the coke to anna; asked "is the coke with anna",
# it goes to look and sees she has it.
name: dialogue_belief_confirmed
arena: leipzig_2016
seed: 1
profile: ideal
known_issue: the check's find_people at anna's believed pose does not see her (the robot stops 0.6 m off and looks the wrong way), so the check ends 'could not find Anna'
staging: {robot: waiting_pose, objects: {coke: kitchen_table}, people: {anna: kitchen}}
operator:
  commands: [get the coke from the kitchen table and deliver it to anna in the kitchen, is the coke with anna,
             that is all]
expect:
  ended_by: operator
  commands: [{outcome: succeeded}]
  events: [summary, check]
  check_confirmed: [true]
  robot_says: [I gave it to her, Let me go and check, "Yes, Anna has the coke"]
  truth: {coke: {held_by: anna}}
