# The same story as exec_hidden_object with every recovery behaviour off (recovery:=false):
# one look from the stand pose, the coke stays hidden, the task fails: the lateral move is what
# finds it.
name: exec_hidden_object_no_recovery
arena: leipzig_2016
seed: 2
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table}
faults:
  object_hidden: [coke]
executor: {recovery: false}
commands:
  - text: grasp the coke from the kitchen table and take it to me
    expect:
      outcome: failed
      tasks: [succeeded, failed, skipped, skipped]
      reasons: [null, NOT_FOUND]
      attempts: {find_objects: [NOT_FOUND]}
      truth: {coke: {location: kitchen_table, held_by: ""}, robot_holding: ""}
