# A belief check with a contradiction: after the robot gave the coke to anna, the simulator
# puts it back on the kitchen table behind the robot's back (a Stage call between the
# commands); asked "is the coke with anna", the robot goes to look, explains the contradiction
# and believes what it saw.
name: dialogue_belief_contradicted
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose, objects: {coke: kitchen_table}, people: {anna: kitchen}}
operator:
  commands: [get the coke from the kitchen table and deliver it to anna in the kitchen, is the coke with anna,
             where is the coke, that is all]
between:
  - after: {kind: summary, n: 1}
    stage: {objects: {coke: kitchen_table}}
expect:
  ended_by: operator
  commands: [{outcome: succeeded}]
  events: [summary, check, answer]
  check_confirmed: [false]
  robot_says: [I gave it to her, "but she does not have it now. I see it on the kitchen table"]
  truth: {coke: {held_by: "", location: kitchen_table}}
