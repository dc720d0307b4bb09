# A cancel in the middle of a plan: the command goal is cancelled while the robot drives to
# the kitchen table; the running task and those after it end cancelled and the robot stops
# where it is.
name: exec_cancel
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table}
commands:
  - text: get the coke from the kitchen table and deliver it to anna in the kitchen
    cancel_at: PLAN/STEP_2_GET_OBJECT/GO_TO
    expect:
      outcome: cancelled
      tasks: [succeeded, cancelled, cancelled, cancelled]
      truth: {robot_holding: ""}
      robot_stopped: true
  - text: go to the kitchen and look for the coke
    keep_beliefs: true
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot_holding: coke}}
