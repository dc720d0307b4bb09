# Object location unknown: the robot starts without the arena's object placements
# (object_priors:=false), so for "look for the soup" it asks where it is; the operator's
# answer is used and the soup is found there.
name: exec_ask_for
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  objects: {soup: sideshelf}
operator:
  rules:
    - {when_robot_says: "where is the (?P<object>\\w+)", reply: "the {object} is on the sideshelf"}
executor: {object_priors: false}
commands:
  - text: look for the soup
    expect:
      outcome: succeeded
      truth: {robot_holding: soup}
      robot_says: [where is the soup]
