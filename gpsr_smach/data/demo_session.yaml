# The demo session (scripts/demo): what the scripted operator says, one step
# at a time, and how the world is staged before each step so that it makes
# sense. The commands are the thesis's (its Appendix D, as in
# data/seed/commands_appendix_d.yaml); between them the operator asks a
# question, asks for the plan before confirming, and asks the robot to check
# a belief after the object was moved behind its back.
#
# step keys: say (the operator's sentence), staging (objects: {object:
# placement|robot|person}, people: {name: place|absent}), rules (extra
# operator rules, as in a scenario file's operator section), title.
steps:
  - title: a question to a person
    say: find a person in the kitchen and say your name
    staging: {people: {anna: kitchen}}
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
  - title: the end
    say: that is all
