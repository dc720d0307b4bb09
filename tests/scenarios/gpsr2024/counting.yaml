# The 2024-2026 counting and comparing commands: counts of objects of a category on a
# placement, of people by posture or by clothes in a room, and the biggest or lightest object
# on a placement. The true answers come from the staging and the arena's sizes and masses
# (leipzig_2016): the robot must say them.
name: gpsr2024_counting
description: the 2024-2026 command set's counting and comparing structures, checked against the truth
arena: leipzig_2016
seed: 1
profile: ideal
staging:
  robot: waiting_pose

commands:
  # countObjOnPlcmt: the desk holds chips and pretzels (snacks) and the soup (food): 2 snacks
  - text: tell me how many snacks there are on the desk
    stage: {reset: true, robot: waiting_pose, objects: {chips: desk, pretzels: desk, soup: desk}}
    expect:
      outcome: succeeded
      robot_says: [i counted 2 snacks on the desk]
  # countPrsInRoom: Daniel and Isabella sit in the living room, Noah stands: 2 sitting
  - text: tell me how many sitting persons are in the living room
    stage: {reset: true, robot: waiting_pose,
            people: {william: absent, noah: living_room, daniel: {at: living_room, posture: sitting},
                     isabella: {at: living_room, posture: sitting}}}
    expect:
      outcome: succeeded
      robot_says: [i counted 2]
  # countClothPrsInRoom: Alfred and Liam wear blue shirts in the office, Michael a blue jacket
  - text: tell me how many people in the office are wearing blue shirts
    stage: {reset: true, robot: waiting_pose,
            people: {alfred: office, liam: {at: office, clothes: blue shirt}, michael: office}}
    expect:
      outcome: succeeded
      robot_says: [i counted 2]
  # tellObjPropOnPlcmt: on the sideshelf the pumper nickel (10 x 8 x 15 cm) is bigger than
  # the apple (8 cm) and the paprika (9 cm)
  - text: tell me what is the biggest object on the sideshelf
    stage: {reset: true, robot: waiting_pose, objects: {apple: sideshelf, paprika: sideshelf, pumper_nickel: sideshelf}}
    expect:
      outcome: succeeded
      robot_says: [the biggest object i saw on the sideshelf is the pumper nickel]
  # tellCatPropOnPlcmt: of the drinks on the bookcase the tea (0.1 kg) is the lightest; the
  # sponge there (0.02 kg) is no drink
  - text: tell me what is the lightest drink on the bookcase
    stage: {reset: true, robot: waiting_pose,
            objects: {tea: bookcase, beer: bookcase, coconut_milk: bookcase, sponge: bookcase}}
    expect:
      outcome: succeeded
      robot_says: [the lightest drink i saw on the bookcase is the tea]
