# Failure story: the person raising their left arm stands where the first look (from the
# kitchen's stand pose, head ahead) does not show them: by the kitchen's east wall, to the
# robot's right. The people search's recovery views turn the head left (nobody there), then
# right: that look finds Anna raising her left arm; the robot goes to her and answers her
# question.
name: exec_story_raised_arm_out_of_view
arena: leipzig_2016
seed: 3
profile: ideal
staging:
  robot: kitchen
  people: {anna: {at: "5.1,4.95,3.1416", gesture: raising_left_arm}}
people:
  anna:
    question: What city is the capital of the Germany?
    answer: Berlin
commands:
  - text: find the person raising their left arm in the kitchen and answer a question
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      attempts: [find_people NOT_FOUND, look OK, find_people NOT_FOUND, look OK, find_people OK]
      robot_says: [berlin]
      truth: {anna: {room: kitchen, gesture: raising_left_arm}, robot: {room: kitchen}}
