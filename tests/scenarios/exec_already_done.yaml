# Already done is done: after taking the coke, "give me the coke" does not look for it again.
# Its get_object ends succeeded (reason OK, "I already have the coke") without a skill call,
# and the robot brings it to the operator. Before, that task failed INVALID_GOAL.
name: exec_already_done
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table}
commands:
  - text: take the coke from the kitchen table
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      truth: {robot_holding: coke}
  - text: give me the coke
    stage:                          # back to the operator, the coke still in the gripper
      reset: false
      robot: waiting_pose
      objects: {coke: robot}
    keep_beliefs: true              # the executor still believes it holds the coke
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded]
      reasons: [OK]
      attempts: {find_objects: [], grasp: [], release: [OK]}
      truth: {coke: {held_by: operator}}
