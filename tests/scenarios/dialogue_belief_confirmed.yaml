# A belief check that holds: the robot gave the coke to anna; asked "is the coke with anna",
# it goes to look and sees she has it.
name: dialogue_belief_confirmed
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose, objects: {coke: kitchen_table}, people: {anna: kitchen}}
operator:
  commands: [get the coke from the kitchen table and deliver it to anna in the kitchen, is the coke with anna,
             that is all]
expect:
  ended_by: operator
  commands: [{outcome: succeeded}]
  events: [summary, check]
  check_confirmed: [true]
  robot_says: [I gave it to her, Let me go and check, "Yes, Anna has the coke; I just saw it with her"]
  truth: {coke: {held_by: anna}}
