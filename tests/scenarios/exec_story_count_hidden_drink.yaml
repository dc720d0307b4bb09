# Failure story: three drinks on the kitchen table (the coke, the beer, the tea; nothing
# else stands there), the coke hidden behind a narrow box from the table's stand pose. The
# count's first view sees two; its other views (a lateral step along the table, another
# side of it) show the coke, and the robot tells the merged count: three.
name: exec_story_count_hidden_drink
arena: leipzig_2016
seed: 2
profile: ideal
staging:
  robot: waiting_pose
  objects: {coke: kitchen_table, beer: kitchen_table, tea: kitchen_table}
faults:
  object_hidden: [coke]
commands:
  - text: tell me how many drinks there are on the kitchen table
    expect:
      outcome: succeeded
      tasks: [succeeded]
      attempts: {count_objects: [OK, OK, OK]}
      robot_says: [i counted 3 drinks on the kitchen table]
