# The plain case: the robot waits at its waiting pose, the coke stands on the kitchen table,
# the operator confirms and gives two commands one after the other.
name: sim_fetch_coke
description: robot at the waiting pose, coke on the kitchen table, a cooperative operator
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  reset: true
  robot: waiting_pose
  objects: {coke: kitchen_table}
operator:
  commands:
    - bring me the coke from the kitchen table
    - go to the bedroom and find emma
