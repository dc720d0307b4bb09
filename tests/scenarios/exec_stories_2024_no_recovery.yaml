# The three failure stories of exec_stories_2024.yaml with recovery off (failures still
# announced): one look, one guide, one view of the count.
# 1. The first look does not show Anna: the find fails NOT_FOUND, and the robot says so.
# 2. Noah stops: the guide fails PERSON_STOPPED, and he stays in the kitchen.
# 3. The count's one view sees two drinks: the robot tells two.
name: exec_stories_2024_no_recovery
description: three 2024 failure stories with recovery off
arena: leipzig_2016
seed: 3
profile: ideal
staging:
  robot: waiting_pose
people:
  anna:
    question: What city is the capital of the Germany?
    answer: Berlin
executor: {recovery: false, announce_failures: true}
commands:
  - text: find the person raising their left arm in the kitchen and answer a question
    stage: {reset: true, robot: kitchen, people: {anna: {at: "5.1,4.95,3.1416", gesture: raising_left_arm}}}
    expect:
      outcome: failed
      tasks: [failed, skipped]
      reasons: [NOT_FOUND]
      attempts: {find_people: [NOT_FOUND]}
      robot_says: [i could not find]
  - text: guide Noah from the sink to the bedroom
    stage: {reset: true, robot: waiting_pose, people: {noah: {at: "3.4,7.2,-2.82", stops_after: 3}}}
    expect:
      outcome: failed
      tasks: [succeeded, failed]
      reasons: [null, PERSON_STOPPED]
      attempts: {guide_person: [PERSON_STOPPED]}
      robot_says: ["please follow me to the bedroom", "i could not guide"]
      truth: {noah: {room: kitchen}}
  - text: tell me how many drinks there are on the kitchen table
    stage:
      reset: true
      robot: waiting_pose
      objects: {coke: kitchen_table, beer: kitchen_table, tea: kitchen_table}
      faults: {object_hidden: [coke]}
    expect:
      outcome: succeeded
      tasks: [succeeded]
      attempts: {count_objects: [OK]}
      robot_says: [i counted 2 drinks on the kitchen table]
