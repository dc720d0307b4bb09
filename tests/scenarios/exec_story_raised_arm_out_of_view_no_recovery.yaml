# The story of exec_story_raised_arm_out_of_view with the recovery behaviours off
# (recovery:=false), failures still announced (announce_failures:=true): one look from the
# kitchen's stand pose, head ahead, shows nobody raising their left arm; the search fails,
# the robot says so, and the question is never asked.
name: exec_story_raised_arm_out_of_view_no_recovery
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
executor: {recovery: false, announce_failures: true}
commands:
  - text: find the person raising their left arm in the kitchen and answer a question
    expect:
      outcome: failed
      tasks: [failed, skipped]
      reasons: [NOT_FOUND]
      attempts: {find_people: [NOT_FOUND]}
      robot_says: [i could not find]
