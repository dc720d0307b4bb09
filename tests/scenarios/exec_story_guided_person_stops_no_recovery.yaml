# The story of exec_story_guided_person_stops with the recovery behaviours off
# (recovery:=false), failures still announced (announce_failures:=true): Noah stops after
# 3 s, the guide fails with PERSON_STOPPED, the robot says it could not guide him, and he
# stays behind, out of the bedroom.
name: exec_story_guided_person_stops_no_recovery
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  people: {noah: {at: "3.4,7.2,-2.82", stops_after: 3}}
executor: {recovery: false, announce_failures: true}
commands:
  - text: guide Noah from the sink to the bedroom
    expect:
      outcome: failed
      tasks: [succeeded, failed]
      reasons: [null, PERSON_STOPPED]
      attempts: {guide_person: [PERSON_STOPPED]}
      robot_says: ["please follow me to the bedroom", "i could not guide"]
      truth: {noah: {room: kitchen}}
