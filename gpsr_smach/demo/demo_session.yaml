# The demo session of leipzig_2016 (scripts/demo): what the scripted operator
# says, one step at a time, and how the world is staged before each step so
# that it makes sense. The commands are all of the thesis's Appendix D
# (data/seed/commands_appendix_d.yaml, in its order but for the fetch and
# delivery, which comes before the belief check), staged as the evaluation
# stages them (tests/scenarios/exec_appendix_d.yaml); between them the operator
# asks questions, asks for the plan once before confirming, and asks the robot
# to check a belief after the object was moved behind its back.
#
# After them come commands of the 2024-2026 command set, in the official generator's
# wording: counting, comparing, a person by gesture, pose and clothes, guiding, the trash.
#
# step keys: say (the operator's sentence), staging (objects: {object:
# placement|robot|person}, people: {name: place|absent|{at, posture, gesture, clothes,
# known, pace, stops_after}}), rules (extra
# operator rules, as in a scenario file's operator section), title, forget.
#
# After a step's staging the demo calls /gpsr/executor/forget (the world was
# staged anew, so what the robot learnt before no longer holds) unless the
# step says `forget: false`: the belief check's staging is the world changing
# behind the robot's back, which the robot is to find out by looking. A step
# that ends with the robot holding something is followed by one that stages
# that object again (staging takes it out of the gripper).
steps:
  - title: find a person and answer a question (the thesis's chapter 3)
    say: find a person in the kitchen and answer a question
    staging: {people: {anna: kitchen}}
  - title: find a person and say something
    say: find a person in the kitchen and say your name
    staging: {people: {anna: kitchen}}
  - say: find a person in the bathroom and answer a question
    staging: {people: {james: bathroom}}
  - say: find a person in the kitchen and say the date
    staging: {people: {anna: kitchen}}
  - say: find a person in the bedroom and say what day is tomorrow
    staging: {people: {emma: bedroom}}
  - say: find a person in the office and tell what time is it
    staging: {people: {alfred: office}}
  - title: a question about what the robot saw
    say: how many people do you see
  - title: go to a room and find an object there
    say: get into the office and look for the soup
    staging: {objects: {soup: desk}}
  - say: get into the bedroom and find pringles
    staging: {objects: {soup: desk, pringles: bedside}}
  - say: go to the kitchen and look for the coke
    staging: {objects: {pringles: bedside, coke: kitchen_table}}
  - say: reach the bedroom and look for sponge
    staging: {objects: {coke: kitchen_table, sponge: bedside}}
  - say: navigate to the office and find the soup
    staging: {objects: {sponge: bedside, soup: desk}}
  - title: fetch and deliver, with the plan explained first
    say: get the coke from the kitchen table and deliver it to anna in the kitchen
    staging: {objects: {soup: desk, coke: kitchen_table}, people: {anna: kitchen}}
    rules:
      - {when_robot_says: "you want me to", reply: explain the plan, times: 1}
  - title: a question about the world
    say: where is the coke
  - title: a belief check (the coke was taken from anna behind the robot's back)
    say: is the coke with anna
    staging: {objects: {coke: kitchen_table}}
    forget: false
  - title: fetch and put down
    say: take the soup form the desk and bring it to the desk
    staging: {objects: {coke: kitchen_table, soup: desk}}
  - say: grasp the coke from the desk and take it to the desk
    staging: {objects: {coke: desk}}
  - title: deliver to a person in another room
    say: grasp the soup from the desk and deliver it to alfred at the office
    staging: {objects: {soup: desk}, people: {alfred: office}}
  - title: bring it to me
    say: grasp the coke from the desk and take it to me
    staging: {objects: {soup: desk, coke: desk}}
  - title: a question about the robot
    say: what time is it
  - title: find a person and follow them
    say: find a person in the kitchen and follow her to the bathroom
    staging: {objects: {coke: kitchen_table}, people: {anna: kitchen}}
  - title: a person and a question in one sentence
    say: get into the kitchen, look for a person and answer a question
    staging: {people: {anna: kitchen}}
  - title: find a person and follow them
    say: navigate to the bedroom, find a person and follow her to the kitchen
    staging: {people: {emma: bedroom}}
  - say: find a person in the kitchen and follow her
    staging: {people: {anna: kitchen, emma: bedroom}}
  - say: find the calling person in the office and follow her to the kitchen
    staging: {people: {noah: office, anna: kitchen}}
  - title: count the drinks on a placement (2024 command set)
    say: tell me how many drinks there are on the bookcase
    staging: {objects: {tea: bookcase, beer: bookcase, coconut_milk: bookcase}, people: {anna: kitchen}}
  - title: compare them
    say: tell me what is the heaviest drink on the bookcase
    staging: {objects: {tea: bookcase, beer: bookcase, coconut_milk: bookcase}}
  - title: a person described by a gesture
    say: find a person raising their left arm in the living room and say your teams name
    staging: {people: {robin: {at: living_room, gesture: raising_left_arm}}}
  - title: the pose of a person, judged from the camera
    say: tell me the pose of the person at the desk
    staging: {people: {alfred: {at: desk, posture: sitting}}}
  - title: a person described by clothes, guided
    say: guide the person wearing a white blouse from the living shelf to the kitchen
    staging: {people: {madison: {at: living_shelf, clothes: white blouse}}}
  - title: count the people in a pose
    say: tell me how many sitting persons are in the kitchen
    staging: {people: {madison: bedroom, sophia: {at: kitchen, posture: sitting}, angel: {at: kitchen, posture: sitting}}}
  - title: throw an object in the trash
    say: take a snack from the desk and throw it in the trash
    staging: {objects: {chips: desk, pretzels: desk}}
  - title: the end
    say: that is all
