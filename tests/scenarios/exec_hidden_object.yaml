# The coke is hidden behind a narrow box from the kitchen table's stand pose (thesis 5.2): the
# first look fails, turning the head does not help, a lateral step (0.4 m) shows it; the robot
# grasps it and brings it.
name: exec_hidden_object
arena: leipzig_2016
seed: 2
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table}
faults:
  object_hidden: [coke]
commands:
  - text: grasp the coke from the kitchen table and take it to me
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded, succeeded]
      # from the stand pose, after the head turn, then after the lateral step
      attempts: [find_objects NOT_FOUND, look OK, find_objects NOT_FOUND, navigate OK, find_objects OK]
      truth: {coke: {held_by: operator}}
