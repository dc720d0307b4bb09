# exec_ask_for with the first hearing of the operator's answer garbled (speech fault on the
# first listen; with seed 8 it garbles "the sideshelf" away rather than losing every word): the robot does not
# understand it, says so and asks again, and the second answer is used.
name: exec_ask_for_misheard
arena: leipzig_2016
seed: 8
profile: ideal
staging:
  robot: waiting_pose
  objects: {soup: sideshelf}
faults:
  fail_attempts: {speech_recognition: [1]}
operator:
  rules:
    - {when_robot_says: "where is the (?P<object>\\w+)", reply: "the {object} is on the sideshelf"}
executor: {object_priors: false}
commands:
  - text: look for the soup
    expect:
      outcome: succeeded
      attempts: {listen: [NOT_UNDERSTOOD, OK]}
      truth: {robot_holding: soup}
      robot_says: [where is the soup, "sorry, i did not understand. where is the soup"]
