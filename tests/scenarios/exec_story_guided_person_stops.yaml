# Failure story: Noah, by the sink (to its right, where the first look from the sink's stand
# pose sees him), guided to the bedroom, stops after 3 s of walking behind the robot. The guide ends with PERSON_STOPPED; the robot goes back to him, asks him
# to come along again, and guides him on: he ends in the bedroom.
name: exec_story_guided_person_stops
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  people: {noah: {at: "3.4,7.2,-2.82", stops_after: 3}}
commands:
  - text: guide Noah from the sink to the bedroom
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded]
      attempts: {guide_person: [PERSON_STOPPED, OK]}
      robot_says: ["please follow me to the bedroom", "please come along with me to the bedroom"]
      truth: {noah: {room: bedroom}, robot: {room: bedroom}}
