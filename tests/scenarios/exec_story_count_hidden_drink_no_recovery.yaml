# The story of exec_story_count_hidden_drink with every recovery behaviour off
# (recovery:=false): one view from the kitchen table's stand pose, where the box hides the
# coke; the robot tells the two drinks it saw.
name: exec_story_count_hidden_drink_no_recovery
arena: leipzig_2016
seed: 2
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table, beer: kitchen_table, tea: kitchen_table}
faults:
  object_hidden: [coke]
executor: {recovery: false}
commands:
  - text: tell me how many drinks there are on the kitchen table
    expect:
      outcome: succeeded
      tasks: [succeeded]
      attempts: {count_objects: [OK]}
      robot_says: [i counted 2 drinks on the kitchen table]
