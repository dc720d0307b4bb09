# The coke is hidden behind a box from the kitchen table's stand pose: the robot finds it only
# after changing its viewpoint (head turn, then a lateral step), then brings it.
name: exec_hidden_object
arena: leipzig_2016
seed: 2
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table}
faults:
  object_hidden: [coke]
known_issue: the viewpoint changes (head turn, lateral step, other side) do not yet reveal the hidden coke
commands:
  - text: grasp the coke from the kitchen table and take it to me
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded, succeeded]
      truth: {coke: {held_by: operator}}
