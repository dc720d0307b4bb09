# Every command of the thesis's Appendix D (data/seed/commands_appendix_d.yaml) in the ideal
# profile, each from a freshly staged world, with the final world it must leave behind.
name: exec_appendix_d
description: the thesis's interpreted commands, run end to end
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  reset: true
  robot: waiting_pose

commands:
  - text: find a person in the kitchen and answer a question
    stage: {robot: waiting_pose}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot: {room: kitchen}}}
  - text: find a person in the kitchen and say your name
    stage: {robot: waiting_pose}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot: {room: kitchen}},
             robot_says: [my name is justina]}
  - text: find a person in the bathroom and answer a question
    stage: {robot: waiting_pose}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot: {room: bathroom}}}
  - text: find a person in the kitchen and say the date
    stage: {robot: waiting_pose}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], robot_says: [today is]}
  - text: find a person in the bedroom and say what day is tomorrow
    stage: {robot: waiting_pose}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot: {room: bedroom}},
             robot_says: [tomorrow is]}
  - text: find a person in the office and tell what time is it
    stage: {robot: waiting_pose}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot: {room: office}},
             robot_says: [it is]}
  - text: get into the office and look for the soup
    stage: {robot: waiting_pose, objects: {soup: desk}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot_holding: soup}}
  - text: get into the bedroom and find pringles
    stage: {robot: waiting_pose, objects: {pringles: bedside}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot_holding: pringles}}
  - text: go to the kitchen and look for the coke
    stage: {robot: waiting_pose, objects: {coke: kitchen_table}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot_holding: coke}}
  - text: reach the bedroom and look for sponge
    stage: {robot: waiting_pose, objects: {sponge: bedside}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot_holding: sponge}}
  - text: navigate to the office and find the soup
    stage: {robot: waiting_pose, objects: {soup: desk}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot_holding: soup}}
  - text: get the coke from the kitchen table and deliver it to anna in the kitchen
    stage: {robot: waiting_pose, objects: {coke: kitchen_table}, people: {anna: kitchen}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded, succeeded, succeeded],
             truth: {coke: {held_by: anna}, robot_holding: ""}}
  - text: take the soup form the desk and bring it to the desk
    stage: {robot: waiting_pose, objects: {soup: desk}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded, succeeded],
             truth: {soup: {location: desk, held_by: ""}, robot_holding: ""}}
  - text: grasp the coke from the desk and take it to the desk
    stage: {robot: waiting_pose, objects: {coke: desk}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded, succeeded],
             truth: {coke: {location: desk, held_by: ""}, robot_holding: ""}}
  - text: grasp the soup from the desk and deliver it to alfred at the office
    stage: {robot: waiting_pose, objects: {soup: desk}, people: {alfred: office}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded, succeeded, succeeded],
             truth: {soup: {held_by: alfred}}}
  - text: grasp the coke from the desk and take it to me
    stage: {robot: waiting_pose, objects: {coke: desk}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded, succeeded, succeeded],
             truth: {coke: {held_by: operator}}}
  - text: find a person in the kitchen and follow her to the bathroom
    stage: {robot: waiting_pose, people: {anna: kitchen}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {anna: {room: bathroom}}}
  - text: get into the kitchen, look for a person and answer a question
    stage: {robot: waiting_pose}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot: {room: kitchen}}}
  - text: navigate to the bedroom, find a person and follow her to the kitchen
    stage: {robot: waiting_pose, people: {emma: bedroom}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {emma: {room: kitchen}}}
  - text: find a person in the kitchen and follow her
    stage: {robot: waiting_pose, people: {anna: kitchen}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {robot: {room: kitchen}}}
  - text: find the calling person in the office and follow her to the kitchen
    stage: {robot: waiting_pose, people: {noah: office}}
    expect: {outcome: succeeded, tasks: [succeeded, succeeded], truth: {noah: {room: kitchen}}}
