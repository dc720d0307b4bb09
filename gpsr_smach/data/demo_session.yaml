# The demo session of leipzig_2016 (scripts/demo): what the scripted operator
# says, one step at a time, and how the world is staged before each step so
# that it makes sense. The commands are the thesis's (its Appendix D, as in
# data/seed/commands_appendix_d.yaml; those that end with the robot holding
# something are left out, since the session goes on with an empty gripper);
# between them the operator asks questions, asks for the plan before
# confirming, and asks the robot to check a belief after the object was moved
# behind its back.
#
# step keys: say (the operator's sentence), staging (objects: {object:
# placement|robot|person}, people: {name: place|absent}), rules (extra
# operator rules, as in a scenario file's operator section), title.
steps:
  - title: a question to a person
    say: find a person in the kitchen and say your name
    staging: {people: {anna: kitchen}}
  - title: a person's question
    say: find a person in the bathroom and answer a question
  - title: fetch and deliver, with the plan explained first
    say: get the coke from the kitchen table and deliver it to anna in the kitchen
    staging: {objects: {coke: kitchen_table}, people: {anna: kitchen}}
    rules:
      - {when_robot_says: "you want me to", reply: explain the plan, times: 1}
  - title: a question about the world
    say: where is the coke
  - title: a belief check (the coke was taken from anna behind the robot's back)
    say: is the coke with anna
    staging: {objects: {coke: kitchen_table}}
  - title: bring it to me
    say: grasp the coke from the desk and take it to me
    staging: {objects: {coke: desk}}
  - title: fetch and put back
    say: take the soup form the desk and bring it to the desk
    staging: {objects: {soup: desk}}
  - title: deliver to a person in another room
    say: grasp the soup from the desk and deliver it to alfred at the office
    staging: {objects: {soup: desk}, people: {alfred: office}}
  - title: questions about the robot and what it saw
    say: what time is it
  - say: how many people do you see
  - title: a person and a question in one sentence
    say: get into the kitchen, look for a person and answer a question
    staging: {people: {anna: kitchen}}
  - title: the end
    say: that is all
