# The 2024-2026 people commands that find, greet or meet someone and then talk: a person
# picked by gesture or clothes among others in the room, a person met by name, the person at
# a placement told about. Where two people could answer, each asks a question of their own, so
# the answer the robot says shows whom it talked to.
name: gpsr2024_people
description: the 2024-2026 command set's talk, answer, greet and meet structures, checked against the truth
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
people:
  michael:
    question: What city is the capital of the Germany?
    answer: Berlin
  alfred:
    question: Which company makes ASIMO?
    answer: Honda
  emma:
    question: Who is the inventor of the Python programming language?
    answer: Guido van Rossum
  ava:
    question: What Apollo was the last to land on the moon?
    answer: Apollo 17
  jacob:
    question: Which robot was the star in the movie Wall-E?
    answer: Wall-E

commands:
  # talkInfoToGestPrsInRoom: Robin raises her left arm in the living room, Noah waves
  - text: tell your teams country to the person raising their left arm in the living room
    stage: {reset: true, robot: waiting_pose,
            people: {william: absent, noah: living_room, robin: {at: living_room, gesture: raising left arm}}}
    expect:
      outcome: succeeded
      robot_says: [my team is from mexico]
      truth: {robot: {room: living_room}}
  # answerToGestPrsInRoom: Michael points to the right in the office, Alfred beside him does
  # not; Michael's question is answered, not Alfred's
  - text: answer the question of the person pointing to the right in the office
    stage: {reset: true, robot: waiting_pose,
            people: {alfred: office, michael: {at: office, gesture: pointing right}}}
    expect:
      outcome: succeeded
      robot_says: [berlin]
      truth: {robot: {room: office}}
  # greetClothDscInRm + answerQuestion: Emma wears the yellow sweater in the bedroom, Jacob
  # (his own question) does not
  - text: salute the person wearing a yellow sweater in the bedroom and answer a quiz
    stage: {reset: true, robot: waiting_pose,
            people: {emma: {at: bedroom, clothes: yellow sweater}, jacob: {at: bedroom, clothes: black jacket}}}
    expect:
      outcome: succeeded
      robot_says: [hello, guido van rossum]
      truth: {robot: {room: bedroom}}
  # greetNameInRm + talkInfo: James in the bathroom is greeted by name
  - text: say hello to james in the bathroom and tell something about yourself
    stage: {reset: true, robot: waiting_pose, people: {james: bathroom}}
    expect:
      outcome: succeeded
      robot_says: [hello james, i am justina, a service robot of team pumas]
      truth: {robot: {room: bathroom}}
  # goToLoc + meetName + talkInfo: at the sink the robot meets Anna, whose face it does not
  # know: it asks her name, then tells her its team's name
  - text: go to the sink then meet anna and tell your teams name
    stage: {reset: true, robot: waiting_pose, people: {anna: {at: sink, known: false}}}
    expect:
      outcome: succeeded
      robot_says: [what is your name, nice to meet you, anna, my team is called pumas]
      truth: {robot: {room: kitchen}}
  # goToLoc + findPrs + answerQuestion: in the bedroom Ava lies by the bed, Jacob stands by the
  # door; the robot goes to Ava, and her question is the one answered (the nearest listener
  # answers: Jacob stands further away)
  - text: navigate to the bedroom then find the lying person and answer a question
    stage: {reset: true, robot: waiting_pose,
            people: {emma: absent, ava: {at: bed, posture: lying}, jacob: "6.0,2.5,0"}}
    expect:
      outcome: succeeded
      robot_says: [apollo 17]
      truth: {robot: {room: bedroom}}
  # meetNameAtLocThenFindInRm: Daniel is met at the living table, then found in the living room
  - text: meet daniel at the living table then find them in the living room
    stage: {reset: true, robot: waiting_pose, people: {william: absent, daniel: {at: living_table, known: false}}}
    expect:
      outcome: succeeded
      robot_says: [what is your name, nice to meet you, daniel]
      truth: {robot: {room: living_room}}
  # tellPrsInfoInLoc: the gesture of Madison, pointing to the left at the tv stand
  - text: tell me the gesture of the person at the tv stand
    stage: {reset: true, robot: waiting_pose, people: {william: absent, madison: {at: tv_stand, gesture: pointing left}}}
    expect:
      outcome: succeeded
      robot_says: [the person at the tv stand is pointing to the left]
  # tellPrsInfoAtLocToPrsAtLoc: Alfred's name, from the desk, told to Anna at the kitchen table
  - text: tell the name of the person at the desk to the person at the kitchen table
    stage: {reset: true, robot: waiting_pose, people: {alfred: desk, anna: kitchen_table}}
    expect:
      outcome: succeeded
      robot_says: [the person at the desk is alfred]
      truth: {robot: {room: kitchen}}
