# An unknown room (RoboCup 2016 GPSR Category III): "guide Noah from the kitchen to the room"
# is ask_operator [room] first, then find Noah, then guide him to "the room". Before anything
# else the robot asks which room, naming what for, and guides Noah to the room named. When
# the operator names no room, the ask fails after its attempts (asking again between them)
# and the guide is skipped, saying why; nothing waits for ever.
name: exec_ask_room
description: ask which room before starting, then guide the person there
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose
  people: {noah: kitchen}
operator:
  rules:
    - {when_robot_says: "which room do you mean", reply: "the bedroom please"}

commands:
  - text: guide noah from the kitchen to the room
    stage: {robot: waiting_pose, people: {noah: kitchen}}
    expect:
      outcome: succeeded
      tasks: [succeeded, succeeded, succeeded]
      robot_says: ["you asked me to guide noah to the room. which room do you mean?", "the bedroom, thank you",
                   "please follow me to the bedroom"]
      # the simulator's guided person walks a metre behind the robot and stops there: at the
      # bedroom's door (in the corridor) when the robot stands in the bedroom
      truth: {robot: {room: bedroom}}
  - text: guide noah from the kitchen to the room
    stage:
      robot: waiting_pose
      people: {noah: kitchen}
      scripts:
        operator:
          rules:
            - {when_robot_says: "which room do you mean", reply: "i do not know"}
    expect:
      outcome: failed
      tasks: [failed, succeeded, skipped]
      reasons: [NOT_UNDERSTOOD, null, NOT_FOUND]
      robot_says: [i cannot guide noah to the room because i do not know which room you mean]
      truth: {noah: {room: kitchen}}
