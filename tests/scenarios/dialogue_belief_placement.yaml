# Belief checks on a placement: the robot believes (its arena priors) the soup is on the desk
# and the coke on the kitchen table, but the coke was staged on the desk. Asked "is the soup on
# the desk", it goes to the desk, looks and confirms; asked "is the coke on the kitchen table",
# it goes there, does not see it and says so.
name: dialogue_belief_placement
arena: leipzig_2016
seed: 1
profile: ideal
staging: {robot: waiting_pose, objects: {soup: desk, coke: desk}}
operator:
  commands: [is the soup on the desk, is the coke on the kitchen table, that is all]
expect:
  ended_by: operator
  commands: []
  events: [check, check]
  check_confirmed: [true, false]
  robot_says: [Let me go and check, "Yes, the soup is on the desk; I just saw it there",
               "but it is not there now"]
