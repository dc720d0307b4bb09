# Three failure stories of the 2024-2026 command set, recovery on (their twin with it off:
# exec_stories_2024_no_recovery.yaml); each command staged from a reset.
# 1. The person raising their left arm stands where the first look (from the kitchen's stand
#    pose, head ahead) does not show them: by the kitchen's east wall, to the robot's right.
#    The people search's recovery views turn the head left (nobody there), then right: that
#    look finds Anna raising her left arm; the robot goes to her and answers her question.
# 2. Noah, by the sink, guided to the bedroom, stops after 3 s of walking behind the robot.
#    The guide ends with PERSON_STOPPED; the robot goes back to him, asks him to come along
#    again, and guides him on: he ends in the bedroom.
# 3. Three drinks on the kitchen table (the coke, the beer, the tea; nothing else stands
#    there), the coke hidden behind a narrow box from the table's stand pose. The count's
#    first view sees two; its other views (a lateral step along the table, another side of
#    it) show the coke, and the robot tells the merged count: three.
name: exec_stories_2024
description: three 2024 failure stories with recovery on
arena: leipzig_2016
seed: 3
profile: ideal
staging:
  robot: waiting_pose
people:
  anna:
    question: What city is the capital of the Germany?
    answer: Berlin
commands:
  - text: find the person raising their left arm in the kitchen and answer a question
    stage: {reset: true, robot: kitchen, people: {anna: {at: "5.1,4.95,3.1416", gesture: raising_left_arm}}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      attempts: [find_people NOT_FOUND, look OK, find_people NOT_FOUND, look OK, find_people OK]
      robot_says: [berlin]
      truth: {anna: {room: kitchen, gesture: raising_left_arm}, robot: {room: kitchen}}
  - text: guide Noah from the sink to the bedroom
    stage: {reset: true, robot: waiting_pose, people: {noah: {at: "3.4,7.2,-2.82", stops_after: 3}}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      attempts: {guide_person: [PERSON_STOPPED, OK]}
      robot_says: ["please follow me to the bedroom", "please come along with me to the bedroom"]
      truth: {noah: {room: bedroom}, robot: {room: bedroom}}
  - text: tell me how many drinks there are on the kitchen table
    stage:
      reset: true
      robot: waiting_pose
      objects: {coke: kitchen_table, beer: kitchen_table, tea: kitchen_table}
      faults: {object_hidden: [coke]}
    expect:
      outcome: succeeded
      tasks: [succeeded]
      attempts: {count_objects: [OK, OK, OK]}
      robot_says: [i counted 3 drinks on the kitchen table]
