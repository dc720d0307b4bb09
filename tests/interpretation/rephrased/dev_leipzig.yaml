# Development set: hand-written rewordings of generated commands (grammars thesis, 2016
# Categories I-III, the 2024-2026 set) in the leipzig_2016 arena, with the task list of the
# command each rewords. Levels follow the 2026 rule: 1 the most formal or complex, 3 the
# simplest and most natural. Styles: polite, filler, contraction, casual_verb, relative,
# reorder, question, ellipsis, described, pronoun, split, punctuation.
#
# Each original is a command printed by the project's generator for the leipzig_2016 arena
# (thesis seed 11, 2016-cat1 seed 12, 2016-cat2 seed 13, 2016-cat3 seed 14, gpsr2024 seed 15;
# counts 200/200/100/100/400); its text and task list are copied unchanged. The rewordings keep
# every named entity in the original's words and mean the same tasks in the same order.
arena: leipzig_2016
items:
  - grammar: gpsr2024
    original: "go to the sink then locate a tea and get it and bring it to me"
    structure: goToLoc+findObj+takeObj+deliverObjToMe
    tasks: [[update_object_location, [tea, sink]], [get_object, [tea, sink]], [save_position, [current_loc]], [deliver_in_position, [tea, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, question, pronoun], text: "Would you please proceed to the sink, locate a tea there, pick it up, and then bring it back to me?"}
      - {level: 2, styles: [contraction, pronoun, split], text: "Go to the sink. Once you're there, find a tea, get it and bring it to me."}
      - {level: 3, styles: [filler, casual_verb, pronoun], text: "hey robot, head to the sink, grab a tea and bring it to me"}
  - grammar: gpsr2024
    original: "go to the kitchen then find a bowl and grasp it and give it to emily in the office"
    structure: goToLoc+findObj+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [bowl, kitchen]], [get_object, [bowl, kitchen]], [find_person_in_room, [emily, office]], [handover_object, [bowl]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "I would like you to go to the kitchen, find a bowl, take hold of it, and hand it over to Emily, who is in the office."}
      - {level: 2, styles: [casual_verb, reorder, pronoun], text: "In the kitchen, find a bowl, then grab it and give it to Emily in the office."}
      - {level: 3, styles: [filler, contraction, casual_verb, pronoun], text: "um, grab a bowl from the kitchen and give it to emily, she's in the office"}
  - grammar: gpsr2024
    original: "go to the bookcase then locate a pumper nickel and grasp it and throw it in the trash"
    structure: goToLoc+findObj+takeObj+putObjInTrash
    tasks: [[update_object_location, [pumper_nickel, bookcase]], [get_object, [pumper_nickel, bookcase]], [put_object_in_location, [trash_bin, pumper_nickel]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Kindly proceed to the bookcase, locate a pumper nickel, grasp it, and dispose of it by throwing it in the trash."}
      - {level: 2, styles: [contraction, casual_verb, reorder, pronoun], text: "Once you're at the bookcase, look for a pumper nickel, then pick it up and throw it in the trash."}
      - {level: 3, styles: [casual_verb, pronoun, punctuation], text: "GO TO THE BOOKCASE, GRAB A PUMPER NICKEL AND THROW IT IN THE TRASH!"}
  - grammar: gpsr2024
    original: "go to the bar then find the person raising their right arm and answer a question"
    structure: goToLoc+findPrs+answerQuestion
    tasks: [[find_person_in_room, [man, bar, raising_right_arm]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described, pronoun], text: "Could you go to the bar, locate the person who is raising their right arm there, and answer a question for them?"}
      - {level: 2, styles: [contraction, described, pronoun, split], text: "Go to the bar. There's someone raising their right arm there; find them and answer a question."}
      - {level: 3, styles: [filler, contraction, casual_verb, described], text: "ok so head to the bar, find whoever's raising their right arm and answer a question"}
  - grammar: gpsr2024
    original: "navigate to the sink then locate the waving person and take them to the living room"
    structure: goToLoc+findPrs+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, sink, waving]], [guide_person, [man, living_room]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, relative, described, pronoun], text: "Please make your way to the sink, locate the person who is waving, and escort them to the living room."}
      - {level: 2, styles: [reorder, described, pronoun], text: "At the sink, find the waving person and take them to the living room."}
      - {level: 3, styles: [contraction, casual_verb, described, pronoun], text: "head over to the sink, find whoever's waving and take them to the living room"}
  - grammar: gpsr2024
    original: "go to the kitchen table then find the person raising their left arm and say the time"
    structure: goToLoc+findPrs+talkInfo
    tasks: [[find_person_in_room, [man, kitchen_table, raising_left_arm]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "I need you to go to the kitchen table, find the person who is raising their left arm, and tell them the time."}
      - {level: 2, styles: [described, split], text: "Go to the kitchen table. Find the person raising their left arm there and say the time."}
      - {level: 3, styles: [filler, contraction, casual_verb, described, pronoun, punctuation], text: "well... walk to the kitchen table, find someone raising their left arm and tell 'em the time"}
  - grammar: gpsr2024
    original: "go to the dining table then meet robin and follow them to the bar"
    structure: goToLoc+meetName+followPrsToRoom
    tasks: [[meet_person, [robin, dining_table]], [follow_person, [robin, bar]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you be so kind as to go to the dining table, meet Robin there, and then follow them to the bar?"}
      - {level: 2, styles: [reorder, pronoun], text: "Meet Robin at the dining table, then follow them to the bar."}
      - {level: 3, styles: [casual_verb, pronoun, punctuation], text: "head to the dining table meet robin and follow them to the bar"}
  - grammar: gpsr2024
    original: "go to the trash bin then meet sophia and tell the day of the week"
    structure: goToLoc+meetName+talkInfo
    tasks: [[meet_person, [sophia, trash_bin]], [wait_for_user_instruction, [the_day_of_the_week]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please go to the trash bin, where you will meet Sophia, and tell her the day of the week."}
      - {level: 2, styles: [pronoun, split], text: "Go to the trash bin and meet Sophia. Then tell her the day of the week."}
      - {level: 3, styles: [filler, reorder, pronoun], text: "so, meet sophia at the trash bin and tell her the day of the week"}
  - grammar: gpsr2024
    original: "take a beer from the bathroom shelf and give it to the waving person in the corridor"
    structure: takeObjFromPlcmt+deliverObjToPrsInRoom
    tasks: [[update_object_location, [beer, bathroom_shelf]], [get_object, [beer, bathroom_shelf]], [find_person_in_room, [man, corridor, waving]], [handover_object, [beer]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described, pronoun], text: "Could you kindly take a beer from the bathroom shelf and give it to the person who is waving in the corridor?"}
      - {level: 2, styles: [casual_verb, reorder, described, pronoun], text: "From the bathroom shelf, take a beer and hand it to the waving person in the corridor."}
      - {level: 3, styles: [casual_verb, described, pronoun], text: "grab a beer off the bathroom shelf and give it to someone waving in the corridor"}
  - grammar: gpsr2024
    original: "grasp a coke from the bar and place it on the tv stand"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [[update_object_location, [coke, bar]], [get_object, [coke, bar]], [put_object_in_location, [tv_stand, coke]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, pronoun], text: "I'd like you to grasp a coke from the bar and then place it on the tv stand."}
      - {level: 2, styles: [polite, casual_verb, pronoun], text: "Take a coke off the bar and put it on the tv stand, please."}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab a coke from the bar and drop it off on the tv stand"}
  - grammar: gpsr2024
    original: "take a pumper nickel from the cabinet and bring it to william in the kitchen"
    structure: takeObjFromPlcmt+deliverObjToNameAtBeac
    tasks: [[update_object_location, [pumper_nickel, cabinet]], [get_object, [pumper_nickel, cabinet]], [find_person_in_room, [william, kitchen]], [handover_object, [pumper_nickel]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please take a pumper nickel from the cabinet and bring it to William, who is currently in the kitchen."}
      - {level: 2, styles: [reorder, pronoun, split], text: "William is in the kitchen. Take a pumper nickel from the cabinet and bring it to him."}
      - {level: 3, styles: [casual_verb, pronoun, punctuation], text: "grab a pumper nickel from the cabinet, bring it to william in the kitchen!!"}
  - grammar: gpsr2024
    original: "get a food from the cabinet and throw it in the trash"
    structure: takeObjFromPlcmt+putObjInTrash
    tasks: [[update_object_location, [food, cabinet]], [get_object, [food, cabinet]], [put_object_in_location, [trash_bin, food]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you mind getting a food from the cabinet and throwing it in the trash?"}
      - {level: 2, styles: [pronoun, split], text: "Get a food from the cabinet. Then throw it in the trash."}
      - {level: 3, styles: [filler, casual_verb, pronoun], text: "uh, grab some food from the cabinet and throw it in the trash"}
  - grammar: gpsr2024
    original: "locate a cloth in the bedroom then take it and bring it to me"
    structure: findObjInRoom+takeObj+deliverObjToMe
    tasks: [[update_object_location, [cloth, bedroom]], [get_object, [cloth, bedroom]], [save_position, [current_loc]], [deliver_in_position, [cloth, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, question, pronoun], text: "Could you please locate a cloth in the bedroom, pick it up, and bring it to me?"}
      - {level: 2, styles: [reorder, pronoun], text: "In the bedroom, look for a cloth, then take it and bring it to me."}
      - {level: 3, styles: [casual_verb], text: "get me a cloth from the bedroom"}
  - grammar: gpsr2024
    original: "locate a snack in the bathroom then get it and give it to the sitting person in the bedroom"
    structure: findObjInRoom+takeObj+deliverObjToPrsInRoom
    tasks: [[update_object_location, [snacks, bathroom]], [get_object, [snacks, bathroom]], [find_person_in_room, [man, bedroom, sitting]], [handover_object, [snacks]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please locate a snack in the bathroom, get it, and give it to the person who is sitting in the bedroom."}
      - {level: 2, styles: [described, pronoun, split], text: "Find a snack in the bathroom. After you get it, give it to the sitting person in the bedroom."}
      - {level: 3, styles: [contraction, casual_verb, described, pronoun], text: "grab a snack from the bathroom and hand it to whoever's sitting in the bedroom"}
  - grammar: gpsr2024
    original: "find a bowl in the living room then take it and place it on the bookcase"
    structure: findObjInRoom+takeObj+placeObjOnPlcmt
    tasks: [[update_object_location, [bowl, living_room]], [get_object, [bowl, living_room]], [put_object_in_location, [bookcase, bowl]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I need you to find a bowl in the living room, take it, and place it on the bookcase."}
      - {level: 2, styles: [contraction, reorder, pronoun], text: "Once you've found a bowl in the living room, take it and put it on the bookcase."}
      - {level: 3, styles: [casual_verb, pronoun], text: "pick up a bowl in the living room and put it on the bookcase"}
  - grammar: gpsr2024
    original: "locate a drink in the office then fetch it and give it to ava in the kitchen"
    structure: findObjInRoom+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [drinks, office]], [get_object, [drinks, office]], [find_person_in_room, [ava, kitchen]], [handover_object, [drinks]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Kindly locate a drink in the office, fetch it, and give it to Ava, who is in the kitchen."}
      - {level: 2, styles: [casual_verb, reorder, pronoun, split], text: "Ava is in the kitchen. Find a drink in the office, fetch it and give it to her."}
      - {level: 3, styles: [filler, casual_verb, pronoun], text: "hey, get a drink from the office and hand it to ava in the kitchen"}
  - grammar: gpsr2024
    original: "locate a person raising their right arm in the bedroom and follow them"
    structure: findPrsInRoom+followPrs
    tasks: [[find_person_in_room, [man, bedroom, raising_right_arm]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described, pronoun], text: "Would you please locate a person who is raising their right arm in the bedroom and follow them?"}
      - {level: 2, styles: [reorder, described, pronoun], text: "In the bedroom, find someone raising their right arm and follow them."}
      - {level: 3, styles: [contraction, described, pronoun], text: "find whoever's raising their right arm in the bedroom, follow them"}
  - grammar: gpsr2024
    original: "find a standing person in the corridor and follow them to the kitchen"
    structure: findPrsInRoom+followPrsToRoom
    tasks: [[find_person_in_room, [man, corridor, standing]], [follow_person, [man, kitchen]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please find a person who is standing in the corridor and follow them until you reach the kitchen."}
      - {level: 2, styles: [contraction, described, pronoun, split], text: "There's a standing person in the corridor. Find them and follow them to the kitchen."}
      - {level: 3, styles: [described, pronoun], text: "find someone standing in the corridor and follow them to the kitchen"}
  - grammar: gpsr2024
    original: "locate a sitting person in the bedroom and answer a quiz"
    structure: findPrsInRoom+answerQuestion
    tasks: [[find_person_in_room, [man, bedroom, sitting]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described, pronoun], text: "Could you locate a person who is sitting in the bedroom and answer a quiz for them?"}
      - {level: 2, styles: [described, split], text: "Find a sitting person in the bedroom. Then answer a quiz."}
      - {level: 3, styles: [filler, described, punctuation], text: "uh find someone sitting in the bedroom and answer a quiz"}
  - grammar: gpsr2024
    original: "locate a person pointing to the left in the living room and lead them to the sideshelf"
    structure: findPrsInRoom+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, living_room, pointing_left]], [guide_person, [man, sideshelf]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "I would like you to locate a person who is pointing to the left in the living room and lead them to the sideshelf."}
      - {level: 2, styles: [reorder, described, pronoun], text: "In the living room, find the person pointing to the left and take them over to the sideshelf."}
      - {level: 3, styles: [casual_verb, described, pronoun], text: "find someone pointing to the left in the living room, walk them to the sideshelf"}
  - grammar: gpsr2024
    original: "meet james in the corridor and follow them"
    structure: meetPrsAtBeac+followPrs
    tasks: [[meet_person, [james, corridor]], [follow_person, [james]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please meet James in the corridor and follow him wherever he goes."}
      - {level: 2, styles: [pronoun, split], text: "James is in the corridor. Meet him and follow him."}
      - {level: 3, styles: [pronoun, punctuation], text: "MEET JAMES IN THE CORRIDOR AND FOLLOW HIM"}
  - grammar: gpsr2024
    original: "meet angel in the office and lead them to the desk"
    structure: meetPrsAtBeac+guidePrsToBeacon
    tasks: [[meet_person, [angel, office]], [guide_person, [angel, desk]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you mind meeting Angel in the office and leading them to the desk?"}
      - {level: 2, styles: [reorder, pronoun], text: "In the office, meet Angel, then lead them to the desk."}
      - {level: 3, styles: [casual_verb, pronoun], text: "meet angel in the office, walk them to the desk"}
  - grammar: gpsr2024
    original: "meet emily in the kitchen and answer a quiz"
    structure: meetPrsAtBeac+answerQuestion
    tasks: [[meet_person, [emily, kitchen]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Could you kindly meet Emily, who is in the kitchen, and answer a quiz?"}
      - {level: 2, styles: [split], text: "Meet Emily in the kitchen. After that, answer a quiz."}
      - {level: 3, styles: [filler], text: "okay so meet emily in the kitchen and answer a quiz"}
  - grammar: gpsr2024
    original: "say hello to emma in the office and say the day of the month"
    structure: greetNameInRm+talkInfo
    tasks: [[find_person_in_room, [emma, office]], [greet_person, [emma]], [wait_for_user_instruction, [the_day_of_the_month]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please greet Emma in the office and then tell her the day of the month."}
      - {level: 2, styles: [contraction, pronoun, split], text: "Emma's in the office. Say hello to her and tell her the day of the month."}
      - {level: 3, styles: [pronoun], text: "say hi to emma in the office and tell her the day of the month"}
  - grammar: gpsr2024
    original: "introduce yourself to liam in the living room and follow them to the bed"
    structure: greetNameInRm+followPrsToRoom
    tasks: [[find_person_in_room, [liam, living_room]], [greet_person, [liam]], [follow_person, [liam, bed]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "I need you to introduce yourself to Liam, who is in the living room, and then follow him to the bed."}
      - {level: 2, styles: [reorder, pronoun], text: "In the living room, introduce yourself to Liam and follow him to the bed."}
      - {level: 3, styles: [filler, pronoun, punctuation], text: "hey robot introduce yourself to liam in the living room then follow him to the bed"}
  - grammar: gpsr2024
    original: "introduce yourself to the person wearing a red sweater in the living room and follow them"
    structure: greetClothDscInRm+followPrs
    tasks: [[find_person_in_room, [man, living_room, red, sweater]], [greet_person, [man]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described, pronoun], text: "Would you kindly introduce yourself to the person in the living room who is wearing a red sweater, and then follow them?"}
      - {level: 2, styles: [described, pronoun, split], text: "Find the person wearing a red sweater in the living room. Introduce yourself and follow them."}
      - {level: 3, styles: [contraction, described, pronoun], text: "introduce yourself to whoever's wearing a red sweater in the living room and follow them"}
  - grammar: gpsr2024
    original: "introduce yourself to the person wearing a gray jacket in the bedroom and answer a quiz"
    structure: greetClothDscInRm+answerQuestion
    tasks: [[find_person_in_room, [man, bedroom, gray, jacket]], [greet_person, [man]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please introduce yourself to the person who is wearing a gray jacket in the bedroom, and then answer a quiz."}
      - {level: 2, styles: [reorder, described], text: "In the bedroom, introduce yourself to the person wearing a gray jacket and answer a quiz."}
      - {level: 3, styles: [described, punctuation], text: "introduce yourself to someone in a gray jacket in the bedroom... then answer a quiz"}
  - grammar: gpsr2024
    original: "tell me how many drinks there are on the kitchen table"
    structure: countObjOnPlcmt
    tasks: [[count_objects, [drinks, kitchen_table]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me how many drinks there are on the kitchen table?"}
      - {level: 2, styles: [question], text: "How many drinks are on the kitchen table?"}
      - {level: 3, styles: [filler, question, punctuation], text: "hey how many drinks are on the kitchen table??"}
  - grammar: gpsr2024
    original: "tell me how many standing persons are in the living room"
    structure: countPrsInRoom
    tasks: [[count_people, [living_room, standing]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, described], text: "I'd like you to tell me how many persons are standing in the living room."}
      - {level: 2, styles: [question, described], text: "How many people are standing in the living room?"}
      - {level: 3, styles: [described], text: "count the people standing in the living room for me"}
  - grammar: gpsr2024
    original: "tell me the name of the person in the office"
    structure: tellPrsInfoInLoc
    tasks: [[tell_person_info, [name, office]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Would you be so kind as to tell me the name of the person who is in the office?"}
      - {level: 2, styles: [contraction, question], text: "What's the name of the person in the office?"}
      - {level: 3, styles: [contraction, question, pronoun, split], text: "who's in the office? tell me their name"}
  - grammar: gpsr2024
    original: "tell me what is the heaviest object on the cupboard"
    structure: tellObjPropOnPlcmt
    tasks: [[tell_extreme_object, [heaviest, cupboard]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you inform me which object on the cupboard is the heaviest?"}
      - {level: 2, styles: [polite, question, split], text: "Which object on the cupboard is the heaviest? Tell me, please."}
      - {level: 3, styles: [contraction, question], text: "what's the heaviest object on the cupboard"}
  - grammar: gpsr2024
    original: "tell the time to the waving person in the kitchen"
    structure: talkInfoToGestPrsInRoom
    tasks: [[find_person_in_room, [man, kitchen, waving]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please tell the time to the person who is waving in the kitchen."}
      - {level: 2, styles: [described, pronoun, split], text: "Someone in the kitchen is waving. Go tell them the time."}
      - {level: 3, styles: [reorder, described], text: "tell the waving person in the kitchen the time"}
  - grammar: gpsr2024
    original: "answer the question of the person raising their left arm in the bedroom"
    structure: answerToGestPrsInRoom
    tasks: [[find_person_in_room, [man, bedroom, raising_left_arm]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "I want you to answer the question of the person who is raising their left arm in the bedroom."}
      - {level: 2, styles: [contraction, reorder, described, pronoun, split], text: "In the bedroom there's a person raising their left arm. Answer their question."}
      - {level: 3, styles: [contraction, described, pronoun], text: "someone's raising their left arm in the bedroom, go answer their question"}
  - grammar: gpsr2024
    original: "follow sophia from the bookcase to the living room"
    structure: followNameFromBeacToRoom
    tasks: [[find_person_in_room, [sophia, bookcase]], [follow_person, [sophia, living_room]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please go to the bookcase, where Sophia is, and follow her from there to the living room."}
      - {level: 2, styles: [pronoun, split], text: "Sophia is at the bookcase. Follow her to the living room."}
      - {level: 3, styles: [filler, punctuation], text: "alright, follow sophia from the bookcase to the living room!"}
  - grammar: gpsr2024
    original: "lead madison from the bookcase to the cupboard"
    structure: guideNameFromBeacToBeac
    tasks: [[find_person_in_room, [madison, bookcase]], [guide_person, [madison, cupboard]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Could you please lead Madison, who is at the bookcase, to the cupboard?"}
      - {level: 2, styles: [contraction, pronoun, split], text: "Madison's at the bookcase. Lead her to the cupboard."}
      - {level: 3, styles: [filler], text: "hey robot, lead madison from the bookcase to the cupboard"}
  - grammar: gpsr2024
    original: "take the person raising their left arm from the cupboard to the living room"
    structure: guidePrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, cupboard, raising_left_arm]], [guide_person, [man, living_room]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "I would like you to guide the person who is raising their left arm from the cupboard to the living room."}
      - {level: 2, styles: [contraction, reorder, described, pronoun, split], text: "At the cupboard there's a person raising their left arm. Take them to the living room."}
      - {level: 3, styles: [contraction, casual_verb, described], text: "walk whoever's raising their left arm at the cupboard to the living room"}
  - grammar: gpsr2024
    original: "guide the person wearing a yellow blouse from the bar to the bedroom"
    structure: guideClothPrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, bar, yellow, blouse]], [guide_person, [man, bedroom]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described], text: "Would you please guide the person who is wearing a yellow blouse from the bar to the bedroom?"}
      - {level: 2, styles: [described, pronoun, split], text: "Someone wearing a yellow blouse is at the bar. Guide them to the bedroom."}
      - {level: 3, styles: [described, punctuation], text: "take the person in the yellow blouse from the bar to the bedroom..."}
  - grammar: gpsr2024
    original: "bring me a shampoo from the bar"
    structure: bringMeObjFromPlcmt
    tasks: [[update_object_location, [shampoo, bar]], [get_object, [shampoo, bar]], [save_position, [current_loc]], [deliver_in_position, [shampoo, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please bring me a shampoo from the bar?"}
      - {level: 2, styles: [reorder], text: "From the bar, bring me a shampoo."}
      - {level: 3, styles: [casual_verb], text: "grab me a shampoo from the bar"}
  - grammar: gpsr2024
    original: "give me a coke from the sink"
    structure: bringMeObjFromPlcmt
    tasks: [[update_object_location, [coke, sink]], [get_object, [coke, sink]], [save_position, [current_loc]], [deliver_in_position, [coke, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I would appreciate it if you could take a coke from the sink and give it to me."}
      - {level: 2, styles: [polite, contraction, pronoun, split], text: "There's a coke on the sink. Bring it to me, please."}
      - {level: 3, styles: [casual_verb], text: "get me a coke from the sink"}
  - grammar: gpsr2024
    original: "tell me what is the heaviest snack on the cupboard"
    structure: tellCatPropOnPlcmt
    tasks: [[tell_extreme_object, [heaviest, cupboard, snacks]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you tell me which snack on the cupboard is the heaviest?"}
      - {level: 2, styles: [question], text: "Which is the heaviest snack on the cupboard?"}
      - {level: 3, styles: [contraction, question], text: "what's the heaviest snack on the cupboard?"}
  - grammar: gpsr2024
    original: "meet michael at the cupboard then look for them in the corridor"
    structure: meetNameAtLocThenFindInRm
    tasks: [[meet_person, [michael, cupboard]], [find_person_in_room, [michael, corridor]]]
    rewordings:
      - {level: 1, styles: [reorder, pronoun], text: "After meeting Michael at the cupboard, proceed to look for him in the corridor."}
      - {level: 2, styles: [pronoun, split], text: "Meet Michael at the cupboard. After that, look for him in the corridor."}
      - {level: 3, styles: [casual_verb, pronoun], text: "meet michael at the cupboard then search for him in the corridor"}
  - grammar: gpsr2024
    original: "tell me how many people in the office are wearing blue t shirts"
    structure: countClothPrsInRoom
    tasks: [[count_people, [office, blue, t_shirt]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described], text: "Would you be so kind as to tell me the number of people in the office who are wearing blue t shirts?"}
      - {level: 2, styles: [question, described], text: "How many people in the office are wearing blue t shirts?"}
      - {level: 3, styles: [question, described], text: "how many people in the office have blue t shirts on?"}
  - grammar: gpsr2024
    original: "tell the gesture of the person at the bed to the person at the bookcase"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [[tell_person_info, [gesture, bed, bookcase]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please find out the gesture of the person at the bed and tell it to the person at the bookcase."}
      - {level: 2, styles: [split], text: "Check what gesture the person at the bed is making. Then tell the person at the bookcase."}
      - {level: 3, styles: [reorder], text: "tell the person at the bookcase the gesture of the person at the bed"}
  - grammar: gpsr2024
    original: "follow the waving person at the dining table"
    structure: followPrsAtLoc
    tasks: [[find_person_in_room, [man, dining_table, waving]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described], text: "Would you kindly follow the person at the dining table who is waving?"}
      - {level: 2, styles: [described, pronoun, split], text: "Someone is waving at the dining table. Follow them."}
      - {level: 3, styles: [contraction, described], text: "follow whoever's waving at the dining table"}
  - grammar: gpsr2024
    original: "say your teams name to the person pointing to the left in the corridor"
    structure: talkInfoToGestPrsInRoom
    tasks: [[find_person_in_room, [man, corridor, pointing_left]], [wait_for_user_instruction, [your_teams_name]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please say your teams name to the person who is pointing to the left in the corridor."}
      - {level: 2, styles: [reorder, described, pronoun], text: "In the corridor, find the person pointing to the left and say your teams name to them."}
      - {level: 3, styles: [filler, reorder, described], text: "ok, tell the person pointing to the left in the corridor your teams name"}
  - grammar: thesis
    original: "find the calling person in the office and say the time"
    tasks: [[find_person_in_room, [man_call, office]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please find the person who is calling in the office and tell them the time."}
      - {level: 3, styles: [contraction, described, pronoun], text: "someone's calling in the office, go tell them the time"}
  - grammar: thesis
    original: "find the calling person in the bathroom and speak what time is it"
    tasks: [[find_person_in_room, [man_call, bathroom]], [wait_for_user_instruction, [what_time_is_it]]]
    rewordings:
      - {level: 1, styles: [polite, question, described, pronoun], text: "Would you find the calling person in the bathroom and tell them what time is it?"}
      - {level: 3, styles: [contraction, described, pronoun], text: "find whoever's calling in the bathroom and tell them what time is it"}
  - grammar: thesis
    original: "look for a person in the bathroom and answer a question"
    tasks: [[find_person_in_room, [bathroom]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I would like you to look for a person in the bathroom and answer a question from them."}
      - {level: 3, styles: [casual_verb], text: "search for someone in the bathroom, answer a question"}
  - grammar: thesis
    original: "grasp the baby sweets from the kitchen table and bring it to the bookcase"
    tasks: [[update_object_location, [baby_sweets, kitchen_table]], [get_object, [baby_sweets, kitchen_table]], [put_object_in_location, [bookcase, baby_sweets]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please grasp the baby sweets that are on the kitchen table and bring them to the bookcase."}
      - {level: 3, styles: [contraction, casual_verb, pronoun], text: "grab the baby sweets off the kitchen table and take 'em to the bookcase"}
  - grammar: thesis
    original: "grasp the apple from the bar and carry it to me"
    tasks: [[update_object_location, [apple, bar]], [get_object, [apple, bar]], [save_position, [current_loc]], [deliver_in_position, [apple, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you mind grasping the apple from the bar and carrying it over to me?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the apple from the bar and bring it to me"}
  - grammar: thesis
    original: "go to the kitchen, find a person and tell what day is today"
    tasks: [[find_person_in_room, [kitchen]], [wait_for_user_instruction, [what_day_is_today]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please go to the kitchen, where you should find a person and tell them what day is today."}
      - {level: 3, styles: [filler, casual_verb, pronoun], text: "um head to the kitchen, find someone and tell them what day is today"}
  - grammar: thesis
    original: "look for a person in the bathroom and follow her to the corridor"
    tasks: [[update_object_location, [man, bathroom]], [get_object, [man, corridor]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you look for a person in the bathroom and then follow her to the corridor?"}
      - {level: 3, styles: [casual_verb, reorder, pronoun], text: "in the bathroom, look around for a person, then follow her to the corridor"}
  - grammar: thesis
    original: "reach the corridor, find a person and speak your name"
    tasks: [[find_person_in_room, [corridor]], [wait_for_user_instruction, [your_name]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, pronoun], text: "Please make your way to the corridor, find a person there, and tell them your name."}
      - {level: 3, styles: [split], text: "go to the corridor. find someone and say your name"}
  - grammar: thesis
    original: "get into the bedroom, find a person and follow her"
    tasks: [[update_object_location, [man, bedroom]], [get_object, [man]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I need you to enter the bedroom, find a person, and follow her."}
      - {level: 3, styles: [casual_verb, pronoun, punctuation], text: "head into the bedroom, find a person and follow her!"}
  - grammar: thesis
    original: "navigate to the office and look for the paprika"
    tasks: [[update_object_location, [paprika, office]], [get_object, [paprika, office]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly navigate to the office and look for the paprika there."}
      - {level: 3, styles: [filler, casual_verb], text: "ok so go to the office and look around for the paprika"}
  - grammar: thesis
    original: "find a person in the living room and follow her"
    tasks: [[update_object_location, [man, living_room]], [get_object, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, pronoun], text: "Would you please find a person who is in the living room and follow her?"}
      - {level: 3, styles: [pronoun, punctuation], text: "FIND SOMEONE IN THE LIVING ROOM AND FOLLOW HER!"}
  - grammar: thesis
    original: "find the calling person in the bedroom and follow her"
    tasks: [[update_object_location, [man_call, bedroom]], [get_object, [man_call]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please find the person who is calling in the bedroom and follow her."}
      - {level: 3, styles: [contraction, described, pronoun, split], text: "someone's calling in the bedroom. find her and follow her"}
  - grammar: thesis
    original: "grasp the cloth from the bathroom shelf and deliver it to Angel which is in the kitchen"
    tasks: [[update_object_location, [cloth, bathroom_shelf]], [get_object, [cloth, bathroom_shelf]], [find_person_in_room, [angel, kitchen]], [handover_object, [cloth]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, pronoun], text: "Could you grasp the cloth from the bathroom shelf and deliver it to Angel, who is in the kitchen?"}
      - {level: 3, styles: [contraction, casual_verb, reorder, pronoun, split], text: "Angel's in the kitchen. grab the cloth from the bathroom shelf and hand it to her"}
  - grammar: thesis
    original: "get into the living room and look for the apple"
    tasks: [[update_object_location, [apple, living_room]], [get_object, [apple, living_room]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go into the living room and look for the apple."}
      - {level: 3, styles: [filler, reorder], text: "uh, look for the apple in the living room"}
  - grammar: thesis
    original: "grasp the cloth from the desk and take it to the tv stand"
    tasks: [[update_object_location, [cloth, desk]], [get_object, [cloth, desk]], [put_object_in_location, [tv_stand, cloth]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, pronoun], text: "I'd like you to grasp the cloth from the desk and take it to the tv stand."}
      - {level: 3, styles: [casual_verb, reorder, pronoun], text: "from the desk, grab the cloth and drop it off at the tv stand"}
  - grammar: thesis
    original: "find the calling person in the living room and answer a question"
    tasks: [[find_person_in_room, [man_call, living_room]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described], text: "Would you be so kind as to find the person who is calling in the living room and answer a question?"}
      - {level: 3, styles: [contraction, described], text: "find whoever's calling in the living room and answer a question"}
  - grammar: thesis
    original: "get into the bathroom and look for the baby sweets"
    tasks: [[update_object_location, [baby_sweets, bathroom]], [get_object, [baby_sweets, bathroom]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please enter the bathroom and look for the baby sweets."}
      - {level: 3, styles: [casual_verb], text: "head into the bathroom and search for the baby sweets"}
  - grammar: thesis
    original: "reach the office and find the cloth"
    tasks: [[update_object_location, [cloth, office]], [get_object, [cloth, office]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb], text: "Kindly make your way to the office and find the cloth."}
      - {level: 3, styles: [punctuation], text: "go to the office, find the cloth..."}
  - grammar: thesis
    original: "take the baby sweets from the bedside and take it to me"
    tasks: [[update_object_location, [baby_sweets, bedside]], [get_object, [baby_sweets, bedside]], [save_position, [current_loc]], [deliver_in_position, [baby_sweets, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you take the baby sweets from the bedside and bring them to me?"}
      - {level: 3, styles: [casual_verb], text: "get me the baby sweets from the bedside"}
  - grammar: thesis
    original: "navigate to the living room, find a person and say what day is tomorrow"
    tasks: [[find_person_in_room, [living_room]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please navigate to the living room, find a person there, and tell them what day is tomorrow."}
      - {level: 3, styles: [pronoun, split], text: "go to the living room. find someone. tell them what day is tomorrow."}
  - grammar: thesis
    original: "get into the bedroom, find a person and say the date"
    tasks: [[find_person_in_room, [bedroom]], [wait_for_user_instruction, [the_date]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I want you to go into the bedroom, find a person, and say the date to them."}
      - {level: 3, styles: [filler, reorder, pronoun], text: "hey robot, find someone in the bedroom and tell them the date"}
  - grammar: thesis
    original: "get the apple from the bathroom shelf and carry it to Mason at the kitchen"
    tasks: [[update_object_location, [apple, bathroom_shelf]], [get_object, [apple, bathroom_shelf]], [find_person_in_room, [mason, kitchen]], [handover_object, [apple]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please get the apple from the bathroom shelf and carry it to Mason, who is at the kitchen."}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the apple off the bathroom shelf and give it to mason at the kitchen"}
  - grammar: thesis
    original: "look for the calling person in the living room and follow her to the office"
    tasks: [[update_object_location, [man_call, living_room]], [get_object, [man_call, office]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described, pronoun], text: "Could you please look for the person who is calling in the living room and follow her to the office?"}
      - {level: 3, styles: [casual_verb, described, pronoun], text: "look around the living room for the calling person, then follow her to the office"}
  - grammar: thesis
    original: "grasp the apple from the desk and deliver it to the cabinet"
    tasks: [[update_object_location, [apple, desk]], [get_object, [apple, desk]], [put_object_in_location, [cabinet, apple]]]
    rewordings:
      - {level: 1, styles: [reorder, pronoun], text: "After grasping the apple from the desk, deliver it to the cabinet."}
      - {level: 3, styles: [casual_verb, pronoun], text: "take the apple off the desk and drop it off at the cabinet"}
  - grammar: thesis
    original: "get the baby sweets from the dining table and take it to Jacob at the corridor"
    tasks: [[update_object_location, [baby_sweets, dining_table]], [get_object, [baby_sweets, dining_table]], [find_person_in_room, [jacob, corridor]], [handover_object, [baby_sweets]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please get the baby sweets from the dining table and take them to Jacob, who is at the corridor."}
      - {level: 3, styles: [contraction, reorder, pronoun], text: "Jacob's at the corridor, bring him the baby sweets from the dining table"}
  - grammar: thesis
    original: "get the cloth from the bar and bring it to Noah which is in the bathroom"
    tasks: [[update_object_location, [cloth, bar]], [get_object, [cloth, bar]], [find_person_in_room, [noah, bathroom]], [handover_object, [cloth]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, pronoun], text: "Would you mind getting the cloth from the bar and bringing it to Noah, who is in the bathroom?"}
      - {level: 3, styles: [contraction, casual_verb, pronoun], text: "grab the cloth from the bar, noah's in the bathroom, bring it to him"}
  - grammar: thesis
    original: "look for the calling person in the kitchen and say the name of your team"
    tasks: [[find_person_in_room, [man_call, kitchen]], [wait_for_user_instruction, [the_name_of_your_team]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please look for the person who is calling in the kitchen and tell them the name of your team."}
      - {level: 3, styles: [contraction, described, punctuation], text: "find whoever's calling in the kitchen & say the name of your team"}
  - grammar: thesis
    original: "find a person in the office and follow her to the living room"
    tasks: [[update_object_location, [man, office]], [get_object, [man, living_room]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, pronoun], text: "I'd like you to find a person in the office and follow her to the living room."}
      - {level: 3, styles: [filler, pronoun], text: "okay so find a person in the office and follow her to the living room"}
  - grammar: thesis
    original: "get the cloth from the dining table and deliver it to Daniel in the corridor"
    tasks: [[update_object_location, [cloth, dining_table]], [get_object, [cloth, dining_table]], [find_person_in_room, [daniel, corridor]], [handover_object, [cloth]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please get the cloth that is on the dining table and deliver it to Daniel in the corridor."}
      - {level: 2, styles: [reorder, pronoun, split], text: "Daniel is in the corridor. Get the cloth from the dining table and give it to him."}
  - grammar: thesis
    original: "navigate to the living room, find a person and tell the day of the week"
    tasks: [[find_person_in_room, [living_room]], [wait_for_user_instruction, [the_day_of_the_week]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you navigate to the living room, find a person there, and tell them the day of the week?"}
      - {level: 3, styles: [reorder, pronoun], text: "in the living room, find someone and tell them the day of the week"}
  - grammar: thesis
    original: "navigate to the corridor, look for a person and say the time"
    tasks: [[find_person_in_room, [corridor]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [reorder, pronoun], text: "Upon reaching the corridor, look for a person and say the time to them."}
      - {level: 3, styles: [filler], text: "well go to the corridor, find somebody, and say the time"}
  - grammar: thesis
    original: "look for a person in the corridor and speak the day of the month"
    tasks: [[find_person_in_room, [corridor]], [wait_for_user_instruction, [the_day_of_the_month]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I need you to look for a person in the corridor and tell them the day of the month."}
      - {level: 3, styles: [contraction, pronoun, punctuation], text: "find someone in the corridor and tell 'em the day of the month!"}
  - grammar: thesis
    original: "get the apple from the kitchen table and carry it to the living table"
    tasks: [[update_object_location, [apple, kitchen_table]], [get_object, [apple, kitchen_table]], [put_object_in_location, [living_table, apple]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you kindly get the apple from the kitchen table and carry it to the living table?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "take the apple off the kitchen table and drop it at the living table"}
  - grammar: thesis
    original: "look for the calling person in the bathroom and say the day of the week"
    tasks: [[find_person_in_room, [man_call, bathroom]], [wait_for_user_instruction, [the_day_of_the_week]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please look for the person who is calling in the bathroom and tell them the day of the week."}
      - {level: 3, styles: [described, pronoun, split], text: "somebody is calling in the bathroom. go tell them the day of the week"}
  - grammar: thesis
    original: "get the paprika from the sink and deliver it to me"
    tasks: [[update_object_location, [paprika, sink]], [get_object, [paprika, sink]], [save_position, [current_loc]], [deliver_in_position, [paprika, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you please get the paprika from the sink and deliver it to me?"}
      - {level: 3, styles: [casual_verb, punctuation], text: "get me the paprika from the sink!"}
  - grammar: thesis
    original: "look for a person in the corridor and follow her to the bedroom"
    tasks: [[update_object_location, [man, corridor]], [get_object, [man, bedroom]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please look for a person in the corridor and, once you find her, follow her to the bedroom."}
      - {level: 3, styles: [pronoun, punctuation], text: "find a person in the corridor follow her to the bedroom"}
  - grammar: thesis
    original: "get the paprika from the tv stand and bring it to Alfred which is in the bathroom"
    tasks: [[update_object_location, [paprika, tv_stand]], [get_object, [paprika, tv_stand]], [find_person_in_room, [alfred, bathroom]], [handover_object, [paprika]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "I would like you to get the paprika from the tv stand and bring it to Alfred, who is in the bathroom."}
      - {level: 3, styles: [contraction, casual_verb, reorder, pronoun], text: "Alfred's in the bathroom - grab the paprika from the tv stand and bring it to him"}
  - grammar: thesis
    original: "get the paprika from the dining table and bring it to Anna in the bathroom"
    tasks: [[update_object_location, [paprika, dining_table]], [get_object, [paprika, dining_table]], [find_person_in_room, [anna, bathroom]], [handover_object, [paprika]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, pronoun], text: "Would you please get the paprika that is on the dining table and bring it to Anna, who is in the bathroom?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the paprika from the dining table and bring it to anna in the bathroom"}
  - grammar: thesis
    original: "find a person in the kitchen and tell your name"
    tasks: [[find_person_in_room, [kitchen]], [wait_for_user_instruction, [your_name]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please find a person in the kitchen and tell them your name."}
      - {level: 3, styles: [pronoun, punctuation], text: "find someone in the kitchen and tell them your name!!"}
  - grammar: thesis
    original: "get into the corridor, look for a person and answer a question"
    tasks: [[find_person_in_room, [corridor]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you go into the corridor, look for a person there, and answer a question?"}
      - {level: 3, styles: [casual_verb], text: "head into the corridor, find someone, answer a question"}
  - grammar: 2016-cat1
    original: "navigate to the bar, pick up the egg from the bar, and hand it to Jacob in the desk."
    tasks: [[go_to_location, [bar]], [update_object_location, [egg, bar]], [get_object, [egg, bar]], [find_person_in_room, [jacob, desk]], [handover_object, [egg]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, relative, pronoun], text: "Please navigate to the bar, pick up the egg from the bar, and hand it to Jacob, who is at the desk."}
      - {level: 3, styles: [casual_verb, pronoun], text: "go to the bar, grab the egg there and hand it to jacob at the desk"}
  - grammar: 2016-cat1
    original: "take the shampoo from the bedside, place it on the dining table, and say something about yourself."
    tasks: [[update_object_location, [shampoo, bedside]], [get_object, [shampoo, bedside]], [put_object_in_location, [dining_table, shampoo]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, pronoun], text: "I'd like you to take the shampoo from the bedside, place it on the dining table, and then say something about yourself."}
      - {level: 3, styles: [casual_verb, pronoun, split], text: "grab the shampoo off the bedside, put it on the dining table. then say something about yourself"}
  - grammar: 2016-cat1
    original: "look for Charlotte in the cabinet, answer a question, and look for Alexander in the cabinet."
    tasks: [[find_person_in_room, [charlotte, cabinet]], [wait_for_user_instruction, [a_question]], [find_person_in_room, [alexander, cabinet]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you look for Charlotte at the cabinet, answer a question, and after that look for Alexander at the cabinet as well?"}
      - {level: 3, styles: [filler], text: "ok so find charlotte at the cabinet, answer a question, then look for alexander at the cabinet too"}
  - grammar: 2016-cat1
    original: "navigate to the kitchen table, take the pumper nickel from the living table, hand it to me, and answer a question."
    tasks: [[go_to_location, [kitchen_table]], [update_object_location, [pumper_nickel, living_table]], [get_object, [pumper_nickel, living_table]], [save_position, [current_loc]], [deliver_in_position, [pumper_nickel, current_loc]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Kindly navigate to the kitchen table first; then take the pumper nickel from the living table, hand it to me, and answer a question."}
      - {level: 3, styles: [filler, pronoun], text: "ok so go to the kitchen table, then get the pumper nickel from the living table, give it to me and answer a question"}
  - grammar: 2016-cat1
    original: "find Sophia in the cabinet, answer a question, and tell your team's country."
    tasks: [[find_person_in_room, [sophia, cabinet]], [wait_for_user_instruction, [a_question]], [wait_for_user_instruction, [your_teams_country]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you please find Sophia at the cabinet, answer a question, and tell her your team's country?"}
      - {level: 3, styles: [contraction, pronoun, split], text: "Sophia's at the cabinet. find her, answer a question and tell your team's country"}
  - grammar: 2016-cat1
    original: "say the time, pick up the sponge from the dining table, and place it on the living table."
    tasks: [[wait_for_user_instruction, [the_time]], [update_object_location, [sponge, dining_table]], [get_object, [sponge, dining_table]], [put_object_in_location, [living_table, sponge]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, pronoun], text: "First, please say the time; then pick up the sponge from the dining table and place it on the living table."}
      - {level: 3, styles: [casual_verb, pronoun], text: "say the time, then grab the sponge off the dining table and put it on the living table"}
  - grammar: 2016-cat1
    original: "take the coconut milk from the dining table, deliver it on the bookcase, and go to the living shelf."
    tasks: [[update_object_location, [coconut_milk, dining_table]], [get_object, [coconut_milk, dining_table]], [put_object_in_location, [bookcase, coconut_milk]], [go_to_location, [living_shelf]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I need you to take the coconut milk from the dining table, deliver it to the bookcase, and then go to the living shelf."}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the coconut milk from the dining table, drop it off on the bookcase and head to the living shelf"}
  - grammar: 2016-cat1
    original: "navigate to the living table, pick up the coconut milk, and bring it to Emma in the living table."
    tasks: [[update_object_location, [coconut_milk, living_table]], [get_object, [coconut_milk, living_table]], [find_person_in_room, [emma, living_table]], [handover_object, [coconut_milk]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, relative, question, pronoun], text: "Could you navigate to the living table, pick up the coconut milk there, and bring it to Emma, who is also at the living table?"}
      - {level: 3, styles: [contraction, casual_verb, reorder, pronoun], text: "at the living table, pick up the coconut milk and give it to emma, she's at the living table too"}
  - grammar: 2016-cat1
    original: "take the coconut milk from the sink, grasp the sponge from the trash bin, and bring it to me."
    tasks: [[update_object_location, [coconut_milk, sink]], [get_object, [coconut_milk, sink]], [update_object_location, [sponge, trash_bin]], [get_object, [sponge, trash_bin]], [save_position, [current_loc]], [deliver_in_position, [sponge, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please take the coconut milk from the sink, then grasp the sponge from the trash bin and bring the sponge to me."}
      - {level: 3, styles: [ellipsis], text: "take the coconut milk from the sink and the sponge from the trash bin, and bring me the sponge"}
  - grammar: 2016-cat1
    original: "grasp the beer from the living table, go to the sink, and go to the living shelf."
    tasks: [[update_object_location, [beer, living_table]], [get_object, [beer, living_table]], [go_to_location, [sink]], [go_to_location, [living_shelf]]]
    rewordings:
      - {level: 1, styles: [ellipsis], text: "Having grasped the beer from the living table, proceed first to the sink and subsequently to the living shelf."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the beer from the living table, go to the sink and then the living shelf"}
  - grammar: 2016-cat1
    original: "tell a joke, find Ethan in the dining table, and answer a question."
    tasks: [[wait_for_user_instruction, [a_joke]], [find_person_in_room, [ethan, dining_table]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you tell a joke, then find Ethan at the dining table and answer a question?"}
      - {level: 3, styles: [split], text: "tell a joke. then find ethan at the dining table and answer a question"}
  - grammar: 2016-cat1
    original: "navigate to the cabinet, locate Alfred, and answer a question."
    tasks: [[find_person_in_room, [alfred, cabinet]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the cabinet, where you will locate Alfred, and answer a question."}
      - {level: 3, styles: [contraction, reorder, pronoun], text: "alfred's at the cabinet, go find him and answer a question"}
  - grammar: 2016-cat1
    original: "go to the bar, get the egg, and place it on the desk."
    tasks: [[update_object_location, [egg, bar]], [get_object, [egg, bar]], [put_object_in_location, [desk, egg]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you mind going to the bar, getting the egg, and placing it on the desk?"}
      - {level: 3, styles: [casual_verb, reorder, pronoun], text: "from the bar, grab the egg and put it on the desk"}
  - grammar: 2016-cat1
    original: "get the coke from the cupboard, hand it to me, and pick up the soup from the sideshelf."
    tasks: [[update_object_location, [coke, cupboard]], [get_object, [coke, cupboard]], [save_position, [current_loc]], [deliver_in_position, [coke, current_loc]], [update_object_location, [soup, sideshelf]], [get_object, [soup, sideshelf]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, pronoun], text: "Please get the coke from the cupboard and hand it to me; after that, pick up the soup from the sideshelf."}
      - {level: 3, styles: [casual_verb], text: "bring me the coke from the cupboard, then pick up the soup from the sideshelf"}
  - grammar: 2016-cat1
    original: "take the pumper nickel from the sideshelf, get the pretzels from the sideshelf, and hand it to Ava in the sink."
    tasks: [[update_object_location, [pumper_nickel, sideshelf]], [get_object, [pumper_nickel, sideshelf]], [update_object_location, [pretzels, sideshelf]], [get_object, [pretzels, sideshelf]], [find_person_in_room, [ava, sink]], [handover_object, [pretzels]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, relative], text: "I'd like you to take the pumper nickel from the sideshelf, get the pretzels from the sideshelf as well, and hand the pretzels to Ava, who is at the sink."}
      - {level: 3, styles: [ellipsis], text: "take the pumper nickel and then the pretzels from the sideshelf, give the pretzels to ava at the sink"}
  - grammar: 2016-cat1
    original: "say your team's affiliation, locate Alexander in the kitchen table, and find Alexander in the living table."
    tasks: [[wait_for_user_instruction, [your_teams_affiliation]], [find_person_in_room, [alexander, kitchen_table]], [find_person_in_room, [alexander, living_table]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please say your team's affiliation, then locate Alexander at the kitchen table, and after that find Alexander at the living table."}
      - {level: 3, styles: [ellipsis], text: "say your team's affiliation, then find alexander at the kitchen table and again at the living table"}
  - grammar: 2016-cat1
    original: "say what day is today, locate Mason in the living table, and answer a question."
    tasks: [[wait_for_user_instruction, [what_day_is_today]], [find_person_in_room, [mason, living_table]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you say what day is today, locate Mason at the living table, and answer a question?"}
      - {level: 3, styles: [filler], text: "uh say what day is today, then find mason at the living table and answer a question"}
  - grammar: 2016-cat1
    original: "pick up the chips from the bathroom shelf, navigate to the kitchen table, and hand it to Liam."
    tasks: [[update_object_location, [chips, bathroom_shelf]], [get_object, [chips, bathroom_shelf]], [find_person_in_room, [liam, kitchen_table]], [handover_object, [chips]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, pronoun], text: "Please pick up the chips from the bathroom shelf, navigate to the kitchen table, and hand them to Liam."}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the chips off the bathroom shelf, go to the kitchen table and hand them to liam"}
  - grammar: 2016-cat1
    original: "locate Alfred in the desk, go to the sideshelf, and say your team's affiliation."
    tasks: [[find_person_in_room, [alfred, desk]], [go_to_location, [sideshelf]], [wait_for_user_instruction, [your_teams_affiliation]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I need you to locate Alfred at the desk, then go to the sideshelf and say your team's affiliation."}
      - {level: 3, styles: [casual_verb, split], text: "find alfred at the desk. after that head over to the sideshelf and say your team's affiliation"}
  - grammar: 2016-cat1
    original: "go to the dining table, find Alfred in the sink, and answer a question."
    tasks: [[go_to_location, [dining_table]], [find_person_in_room, [alfred, sink]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please go to the dining table, then find Alfred at the sink and answer a question?"}
      - {level: 3, styles: [punctuation], text: "go to the dining table, then find alfred at the sink and answer a question!"}
  - grammar: 2016-cat1
    original: "grasp the bowl from the dining table, tell the day of the month, and tell a joke."
    tasks: [[update_object_location, [bowl, dining_table]], [get_object, [bowl, dining_table]], [wait_for_user_instruction, [the_day_of_the_month]], [wait_for_user_instruction, [a_joke]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "Please grasp the bowl from the dining table, and then tell the day of the month as well as a joke."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the bowl from the dining table, then tell the day of the month and a joke"}
  - grammar: 2016-cat1
    original: "find Michael in the dining table, look for Sophia in the living table, and answer a question."
    tasks: [[find_person_in_room, [michael, dining_table]], [find_person_in_room, [sophia, living_table]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, question, ellipsis], text: "Could you find Michael at the dining table, then Sophia at the living table, and answer a question?"}
      - {level: 3, styles: [ellipsis], text: "find michael at the dining table and sophia at the living table, then answer a question"}
  - grammar: 2016-cat1
    original: "look for Madison in the living table, take the tray from the living shelf, and bring it to Jacob in the dining table."
    tasks: [[find_person_in_room, [madison, living_table]], [update_object_location, [tray, living_shelf]], [get_object, [tray, living_shelf]], [find_person_in_room, [jacob, dining_table]], [handover_object, [tray]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please look for Madison at the living table; then take the tray from the living shelf and bring it to Jacob, who is at the dining table."}
      - {level: 3, styles: [casual_verb, pronoun], text: "find madison at the living table, then grab the tray off the living shelf and bring it to jacob at the dining table"}
  - grammar: 2016-cat1
    original: "tell the day of the month, go to the living table, and say what day is today."
    tasks: [[wait_for_user_instruction, [the_day_of_the_month]], [go_to_location, [living_table]], [wait_for_user_instruction, [what_day_is_today]]]
    rewordings:
      - {level: 1, styles: [relative], text: "Begin by telling the day of the month; afterwards, proceed to the living table, where you should say what day is today."}
      - {level: 3, styles: [punctuation], text: "tell the day of the month... then go to the living table and say what day is today"}
  - grammar: 2016-cat1
    original: "pick up the plate from the kitchen table, give it to Michael in the kitchen table, and locate Charlotte in the bed."
    tasks: [[update_object_location, [plate, kitchen_table]], [get_object, [plate, kitchen_table]], [find_person_in_room, [michael, kitchen_table]], [handover_object, [plate]], [find_person_in_room, [charlotte, bed]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, relative, question, pronoun], text: "Could you pick up the plate from the kitchen table, give it to Michael, who is at the kitchen table, and then locate Charlotte at the bed?"}
      - {level: 3, styles: [casual_verb, pronoun, split], text: "grab the plate from the kitchen table and give it to michael at the kitchen table. then find charlotte at the bed"}
  - grammar: 2016-cat1
    original: "look for Noah in the sink, get the egg from the living shelf, and say your team's name."
    tasks: [[find_person_in_room, [noah, sink]], [update_object_location, [egg, living_shelf]], [get_object, [egg, living_shelf]], [wait_for_user_instruction, [your_teams_name]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please start by looking for Noah at the sink; then get the egg from the living shelf and, finally, say your team's name."}
      - {level: 3, styles: [casual_verb, punctuation], text: "find noah at the sink, grab the egg off the living shelf, say your team's name!"}
  - grammar: 2016-cat1
    original: "go to the dining table, get the pumper nickel from the sink, and grasp the chips from the desk."
    tasks: [[go_to_location, [dining_table]], [update_object_location, [pumper_nickel, sink]], [get_object, [pumper_nickel, sink]], [update_object_location, [chips, desk]], [get_object, [chips, desk]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you go to the dining table, then get the pumper nickel from the sink and grasp the chips from the desk?"}
      - {level: 3, styles: [ellipsis], text: "go to the dining table, then get the pumper nickel from the sink and the chips from the desk"}
  - grammar: 2016-cat1
    original: "tell what day is tomorrow, get the chips from the living shelf, hand it to me, and answer a question."
    tasks: [[wait_for_user_instruction, [what_day_is_tomorrow]], [update_object_location, [chips, living_shelf]], [get_object, [chips, living_shelf]], [save_position, [current_loc]], [deliver_in_position, [chips, current_loc]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please tell what day is tomorrow, then get the chips from the living shelf, hand them to me, and answer a question."}
      - {level: 3, styles: [casual_verb], text: "tell what day is tomorrow, get me the chips from the living shelf and answer a question"}
  - grammar: 2016-cat1
    original: "locate Taylor in the dining table, get the egg from the bedside, and take the soap from the tv stand."
    tasks: [[find_person_in_room, [taylor, dining_table]], [update_object_location, [egg, bedside]], [get_object, [egg, bedside]], [update_object_location, [soap, tv_stand]], [get_object, [soap, tv_stand]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "I would like you to locate Taylor at the dining table, and then get the egg from the bedside and the soap from the tv stand."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "find taylor at the dining table, then grab the egg from the bedside and the soap from the tv stand"}
  - grammar: 2016-cat1
    original: "pick up the sponge from the living table, pick up the shampoo from the tv stand, and tell something about yourself."
    tasks: [[update_object_location, [sponge, living_table]], [get_object, [sponge, living_table]], [update_object_location, [shampoo, tv_stand]], [get_object, [shampoo, tv_stand]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, ellipsis], text: "Please pick up the sponge from the living table and the shampoo from the tv stand, and then tell something about yourself."}
      - {level: 3, styles: [casual_verb, ellipsis, split], text: "grab the sponge off the living table and the shampoo off the tv stand. then tell something about yourself"}
  - grammar: 2016-cat1
    original: "grasp the shampoo from the drawer, tell the day of the week, and tell the time."
    tasks: [[update_object_location, [shampoo, drawer]], [get_object, [shampoo, drawer]], [wait_for_user_instruction, [the_day_of_the_week]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, question, ellipsis], text: "Could you grasp the shampoo from the drawer and then tell the day of the week and the time?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the shampoo from the drawer then tell the day of the week and the time"}
  - grammar: 2016-cat1
    original: "look for Ava in the kitchen table, look for Emily in the living table, and answer a question."
    tasks: [[find_person_in_room, [ava, kitchen_table]], [find_person_in_room, [emily, living_table]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "Please look for Ava at the kitchen table and then for Emily at the living table, and answer a question."}
      - {level: 3, styles: [ellipsis], text: "look for ava at the kitchen table, then emily at the living table, then answer a question"}
  - grammar: 2016-cat2
    original: "Please locate Isabella in the desk, and escort her to the kitchen."
    tasks: [[find_person_in_room, [isabella, desk]], [guide_person, [isabella, kitchen]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you kindly locate Isabella at the desk and escort her to the kitchen?"}
      - {level: 3, styles: [contraction, pronoun], text: "isabella's at the desk, take her to the kitchen"}
  - grammar: 2016-cat2
    original: "Robot please look for Liam in the bathroom, locate the raising right arm person in the office, and follow him."
    tasks: [[find_person_in_room, [liam, bathroom]], [find_person_in_room, [man, office, raising_right_arm]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, described, pronoun], text: "Please look for Liam in the bathroom; then locate the raising right arm person in the office and follow him."}
      - {level: 3, styles: [filler, described, pronoun], text: "hey robot, find liam in the bathroom, then find the raising right arm person in the office and follow him"}
  - grammar: 2016-cat2
    original: "Could you please get the pretzels from the kitchen table, bring it to Madison in the living table, and follow her."
    tasks: [[update_object_location, [pretzels, kitchen_table]], [get_object, [pretzels, kitchen_table]], [find_person_in_room, [madison, living_table]], [handover_object, [pretzels]], [follow_person, [madison]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, pronoun], text: "Could you get the pretzels from the kitchen table, bring them to Madison, who is at the living table, and then follow her?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the pretzels off the kitchen table, give them to madison at the living table and follow her"}
  - grammar: 2016-cat2
    original: "Please guide William from the dining table to the bed, look for the pointing right person in the corridor, and take him to the corridor."
    tasks: [[find_person_in_room, [william, dining_table]], [guide_person, [william, bed]], [find_person_in_room, [man, corridor, pointing_right]], [guide_person, [man, corridor]]]
    rewordings:
      - {level: 1, styles: [polite, described, pronoun], text: "Please guide William from the dining table to the bed; afterwards, look for the pointing right person in the corridor and take him to the corridor."}
      - {level: 3, styles: [described, pronoun, split], text: "take william from the dining table to the bed. then find the person pointing right in the corridor and take him to the corridor"}
  - grammar: 2016-cat2
    original: "Please put a chips on the desk, look for a plate in the corridor, and deliver a bisquits on the living table."
    tasks: [[get_object, [chips]], [put_object_in_location, [desk, chips]], [update_object_location, [plate, corridor]], [get_object, [plate, corridor]], [get_object, [bisquits]], [put_object_in_location, [living_table, bisquits]]]
    rewordings:
      - {level: 1, styles: [polite, contraction], text: "I'd like you to put some chips on the desk, look for a plate in the corridor, and then deliver some bisquits to the living table."}
      - {level: 3, styles: [casual_verb], text: "put chips on the desk, find a plate in the corridor, then drop bisquits off on the living table"}
  - grammar: 2016-cat2
    original: "Robot please find a egg in the living room, and put it on the dining table."
    tasks: [[update_object_location, [egg, living_room]], [get_object, [egg, living_room]], [put_object_in_location, [dining_table, egg]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you please find an egg in the living room and put it on the dining table?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab an egg from the living room and put it on the dining table"}
  - grammar: 2016-cat2
    original: "Could you get the baby sweets from the cabinet, escort Jacob from the sink to the exit, and follow Madison who is at the kitchen table."
    tasks: [[update_object_location, [baby_sweets, cabinet]], [get_object, [baby_sweets, cabinet]], [find_person_in_room, [jacob, sink]], [guide_person, [jacob, exit]], [find_person_in_room, [madison, kitchen_table]], [follow_person, [madison]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Could you get the baby sweets from the cabinet, then escort Jacob from the sink to the exit, and finally follow Madison, who is at the kitchen table?"}
      - {level: 3, styles: [split], text: "get the baby sweets from the cabinet. take jacob from the sink to the exit. then follow madison at the kitchen table"}
  - grammar: 2016-cat2
    original: "Please put a egg on the sink, find the waving person in the bedroom, and guide him to the exit."
    tasks: [[get_object, [egg]], [put_object_in_location, [sink, egg]], [find_person_in_room, [man, bedroom, waving]], [guide_person, [man, exit]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please put an egg on the sink, then find the person who is waving in the bedroom and guide him to the exit."}
      - {level: 3, styles: [contraction, casual_verb, described, pronoun], text: "put an egg on the sink, find whoever's waving in the bedroom and walk him to the exit"}
  - grammar: 2016-cat2
    original: "escort Michael from the desk to the cabinet, look for William in the tv stand, and take him to the exit."
    tasks: [[find_person_in_room, [michael, desk]], [guide_person, [michael, cabinet]], [find_person_in_room, [william, tv_stand]], [guide_person, [william, exit]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you escort Michael from the desk to the cabinet, then look for William at the tv stand and take him to the exit?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "walk michael from the desk to the cabinet, then find william at the tv stand and take him to the exit"}
  - grammar: 2016-cat2
    original: "find Mason in the bedroom, follow him, and navigate to the desk."
    tasks: [[update_object_location, [mason, bedroom]], [get_object, [mason]], [go_to_location, [desk]]]
    rewordings:
      - {level: 1, styles: [relative, pronoun], text: "Find Mason, who is in the bedroom, and follow him; once you have done so, navigate to the desk."}
      - {level: 3, styles: [casual_verb, pronoun], text: "find mason in the bedroom and follow him, then head to the desk"}
  - grammar: 2016-cat2
    original: "Please find a bowl in the kitchen, and bring it to me."
    tasks: [[update_object_location, [bowl, kitchen]], [get_object, [bowl, kitchen]], [save_position, [current_loc]], [deliver_in_position, [bowl, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you be so kind as to find a bowl in the kitchen and bring it to me?"}
      - {level: 3, styles: [casual_verb, punctuation], text: "GET ME A BOWL FROM THE KITCHEN"}
  - grammar: 2016-cat2
    original: "Robot please follow Emma who is at the kitchen table, go to the sink, and look for a paprika in the office."
    tasks: [[find_person_in_room, [emma, kitchen_table]], [follow_person, [emma]], [go_to_location, [sink]], [update_object_location, [paprika, office]], [get_object, [paprika, office]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please follow Emma, who is at the kitchen table; then go to the sink and look for a paprika in the office."}
      - {level: 3, styles: [casual_verb], text: "follow emma at the kitchen table, head to the sink, then look for a paprika in the office"}
  - grammar: 2016-cat2
    original: "Could you tell what day is today, get the pumper nickel from the desk, and escort Ava from the living table to the office."
    tasks: [[wait_for_user_instruction, [what_day_is_today]], [update_object_location, [pumper_nickel, desk]], [get_object, [pumper_nickel, desk]], [find_person_in_room, [ava, living_table]], [guide_person, [ava, office]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell what day is today, get the pumper nickel from the desk, and escort Ava from the living table to the office?"}
      - {level: 3, styles: [casual_verb], text: "tell what day is today, grab the pumper nickel from the desk, then take ava from the living table to the office"}
  - grammar: 2016-cat2
    original: "Please locate the waving person in the living room, follow him, and follow William who is at the tv stand."
    tasks: [[find_person_in_room, [man, living_room, waving]], [follow_person, [man]], [find_person_in_room, [william, tv_stand]], [follow_person, [william]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please locate the person who is waving in the living room and follow him, and then follow William, who is at the tv stand, as well."}
      - {level: 3, styles: [ellipsis, described, pronoun], text: "find the waving person in the living room and follow him, then william at the tv stand"}
  - grammar: 2016-cat2
    original: "Could you say your team's country, locate a egg in the living room, and give it to me."
    tasks: [[wait_for_user_instruction, [your_teams_country]], [update_object_location, [egg, living_room]], [get_object, [egg, living_room]], [save_position, [current_loc]], [deliver_in_position, [egg, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you say your team's country, then locate an egg in the living room and give it to me?"}
      - {level: 3, styles: [casual_verb], text: "say your team's country, then get me an egg from the living room"}
  - grammar: 2016-cat3
    original: "Could you please locate a drinks in the office, follow William who is at the sink, and locate Emily in the corridor."
    tasks: [[update_object_location, [drinks, office]], [get_object, [drinks, office]], [find_person_in_room, [william, sink]], [follow_person, [william]], [find_person_in_room, [emily, corridor]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Could you please locate one of the drinks in the office, then follow William, who is at the sink, and finally locate Emily in the corridor?"}
      - {level: 3, styles: [filler], text: "ok, find one of the drinks in the office, follow william at the sink, then find emily in the corridor"}
  - grammar: 2016-cat3
    original: "Could you find the waving person in the office, guide him to the room, and say something about yourself."
    tasks: [[ask_operator, [room]], [find_person_in_room, [man, office, waving]], [guide_person, [man, room]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, described, pronoun], text: "Could you find the person who is waving in the office, guide him to the room, and say something about yourself?"}
      - {level: 3, styles: [contraction, described, pronoun], text: "find whoever's waving in the office, take him to the room and say something about yourself"}
  - grammar: 2016-cat3
    original: "Robot please find the pointing left person in the bathroom, escort him to the room, and get the tray from the sink."
    tasks: [[ask_operator, [room]], [find_person_in_room, [man, bathroom, pointing_left]], [guide_person, [man, room]], [update_object_location, [tray, sink]], [get_object, [tray, sink]]]
    rewordings:
      - {level: 1, styles: [polite, described, pronoun], text: "Please find the person pointing left in the bathroom and escort him to the room; after that, get the tray from the sink."}
      - {level: 3, styles: [filler, casual_verb, described, pronoun], text: "hey robot find the person pointing left in the bathroom, walk him to the room and grab the tray from the sink"}
  - grammar: 2016-cat3
    original: "go to the drawer, guide Emily from the kitchen to the kitchen table, and look for a person in the desk."
    tasks: [[go_to_location, [drawer]], [find_person_in_room, [emily, kitchen]], [guide_person, [emily, kitchen_table]], [find_person_in_room, [desk]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go to the drawer, then guide Emily from the kitchen to the kitchen table, and afterwards look for a person at the desk."}
      - {level: 3, styles: [split], text: "go to the drawer. take emily from the kitchen to the kitchen table. look for a person at the desk."}
  - grammar: 2016-cat3
    original: "get the containers from the desk, hand it to Madison in the office, and guide her to the living table."
    tasks: [[update_object_location, [containers, desk]], [get_object, [containers, desk]], [find_person_in_room, [madison, office]], [handover_object, [containers]], [guide_person, [madison, living_table]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, relative, pronoun], text: "I'd like you to get the containers from the desk, hand them to Madison, who is in the office, and guide her to the living table."}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the containers off the desk, hand them to madison in the office, then walk her to the living table"}
  - grammar: 2016-cat3
    original: "Could you grasp the apple from the trash bin, bring it to Emily in the corridor, and escort her to the room."
    tasks: [[ask_operator, [room]], [update_object_location, [apple, trash_bin]], [get_object, [apple, trash_bin]], [find_person_in_room, [emily, corridor]], [handover_object, [apple]], [guide_person, [emily, room]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, pronoun], text: "Could you grasp the apple from the trash bin, bring it to Emily, who is in the corridor, and escort her to the room?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab the apple from the trash bin, give it to emily in the corridor and take her to the room"}
  - grammar: 2016-cat3
    original: "Could you locate a food in the bathroom, and deliver it to me."
    tasks: [[update_object_location, [food, bathroom]], [get_object, [food, bathroom]], [save_position, [current_loc]], [deliver_in_position, [food, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you kindly locate a food in the bathroom and deliver it to me?"}
      - {level: 3, styles: [casual_verb, punctuation], text: "get me some food from the bathroom..."}
  - grammar: 2016-cat3
    original: "place a tray on the kitchen, place a cloth on the dining table, and find a person in the kitchen table."
    tasks: [[get_object, [tray]], [put_object_in_location, [kitchen, tray]], [get_object, [cloth]], [put_object_in_location, [dining_table, cloth]], [find_person_in_room, [kitchen_table]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "Please place a tray in the kitchen and a cloth on the dining table, and then find a person at the kitchen table."}
      - {level: 3, styles: [ellipsis], text: "put a tray in the kitchen and a cloth on the dining table, then find someone at the kitchen table"}
  - grammar: 2016-cat3
    original: "Robot please look for a food in the office, say a joke, and escort Emily from the bedroom to the cabinet."
    tasks: [[update_object_location, [food, office]], [get_object, [food, office]], [wait_for_user_instruction, [a_joke]], [find_person_in_room, [emily, bedroom]], [guide_person, [emily, cabinet]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please look for a food in the office, say a joke, and then escort Emily from the bedroom to the cabinet."}
      - {level: 3, styles: [filler], text: "um look for some food in the office, tell a joke, then take emily from the bedroom to the cabinet"}
  - grammar: 2016-cat3
    original: "Robot please find the pointing left person in the corridor, follow him, and follow Emma who is at the sink."
    tasks: [[find_person_in_room, [man, corridor, pointing_left]], [follow_person, [man]], [find_person_in_room, [emma, sink]], [follow_person, [emma]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, pronoun], text: "Please find the person pointing left in the corridor and follow him, and after that follow Emma, who is at the sink, too."}
      - {level: 3, styles: [ellipsis, described, pronoun], text: "find the pointing left person in the corridor and follow him, then emma at the sink"}
  - grammar: 2016-cat3
    original: "Robot please locate a person in the bed, locate a person in the sink, and answer a question."
    tasks: [[find_person_in_room, [bed]], [find_person_in_room, [sink]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "Please locate a person at the bed and another person at the sink, and answer a question."}
      - {level: 3, styles: [ellipsis], text: "find a person at the bed, then one at the sink, and answer a question"}
  - grammar: 2016-cat3
    original: "Could you please take the toiletries from the tv stand, grasp the tray from the cupboard, and follow Emma who is at the dining table."
    tasks: [[update_object_location, [toiletries, tv_stand]], [get_object, [toiletries, tv_stand]], [update_object_location, [tray, cupboard]], [get_object, [tray, cupboard]], [find_person_in_room, [emma, dining_table]], [follow_person, [emma]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, ellipsis], text: "Could you please take the toiletries from the tv stand and the tray from the cupboard, and then follow Emma, who is at the dining table?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the toiletries off the tv stand and the tray from the cupboard, then follow emma at the dining table"}
  - grammar: 2016-cat3
    original: "Please tell your team's name, guide Charlotte from the bedroom to the room, and follow Noah who is at the bed."
    tasks: [[ask_operator, [room]], [wait_for_user_instruction, [your_teams_name]], [find_person_in_room, [charlotte, bedroom]], [guide_person, [charlotte, room]], [find_person_in_room, [noah, bed]], [follow_person, [noah]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please tell your team's name, then guide Charlotte from the bedroom to the room, and finally follow Noah, who is at the bed."}
      - {level: 3, styles: [filler], text: "alright, tell your team's name, take charlotte from the bedroom to the room, then follow noah at the bed"}
  - grammar: 2016-cat3
    original: "Could you please find a candies in the bathroom, and give it to Ethan in the living table."
    tasks: [[update_object_location, [candies, bathroom]], [get_object, [candies, bathroom]], [find_person_in_room, [ethan, living_table]], [handover_object, [candies]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question, pronoun], text: "Could you please find one of the candies in the bathroom and give it to Ethan, who is at the living table?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "grab one of the candies in the bathroom and hand it to ethan at the living table"}
  - grammar: 2016-cat3
    original: "Could you pick up the soup from the living room, locate a candies in the bathroom, and deliver it to Robin in the dining table."
    tasks: [[update_object_location, [soup, living_room]], [get_object, [soup, living_room]], [update_object_location, [candies, bathroom]], [get_object, [candies, bathroom]], [find_person_in_room, [robin, dining_table]], [handover_object, [candies]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, relative, question, pronoun], text: "Could you pick up the soup from the living room, then locate one of the candies in the bathroom and deliver it to Robin, who is at the dining table?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "pick up the soup in the living room, find one of the candies in the bathroom and bring it to robin at the dining table"}
