# Final held-out set: hand-written rewordings of generated commands (the thesis grammar,
# 2016 Category I, the 2024-2026 set) in the leipzig_2016 arena, drawn with seeds no other
# set uses, with the task list of the command each rewords. Levels follow the 2026 rule: 1 the
# most formal or complex, 3 the simplest and most natural.
items:
  - grammar: thesis
    arena: leipzig_2016
    original: "get the cloth from the sideshelf and take it to the sink"
    tasks: [[update_object_location, [cloth, sideshelf]], [get_object, [cloth, sideshelf]], [put_object_in_location, [sink, cloth]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly retrieve the cloth from the sideshelf and then carry it over to the sink?"}
      - {level: 3, styles: [casual_verb], text: "grab the cloth off the sideshelf and drop it at the sink"}
  - grammar: thesis
    arena: leipzig_2016
    original: "get into the office, find a person and follow her"
    tasks: [[update_object_location, [man, office]], [get_object, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please proceed into the office, where you should find a person and then follow her."}
      - {level: 3, styles: [casual_verb, split], text: "Head into the office. Find a person and follow her."}
  - grammar: thesis
    arena: leipzig_2016
    original: "take the cloth from the desk and bring it to Alfred at the corridor"
    tasks: [[update_object_location, [cloth, desk]], [get_object, [cloth, desk]], [find_person_in_room, [alfred, corridor]], [handover_object, [cloth]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to take the cloth from the desk and bring it to Alfred, who is at the corridor."}
      - {level: 3, styles: [casual_verb], text: "grab the cloth off the desk and hand it to Alfred at the corridor"}
  - grammar: thesis
    arena: leipzig_2016
    original: "take the cloth from the desk and deliver it to me"
    tasks: [[update_object_location, [cloth, desk]], [get_object, [cloth, desk]], [save_position, [current_loc]], [deliver_in_position, [cloth, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please collect the cloth from the desk and deliver it to me?"}
      - {level: 3, styles: [casual_verb, reorder], text: "bring me the cloth from the desk, thanks"}
  - grammar: thesis
    arena: leipzig_2016
    original: "go to the bedroom, look for a person and say what day is tomorrow"
    tasks: [[find_person_in_room, [bedroom]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [casual_verb, punctuation], text: "Proceed to the bedroom, search for a person there, and, once you have found one, say what day is tomorrow."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "head to the bedroom, find a person, say what day is tomorrow"}
  - grammar: thesis
    arena: leipzig_2016
    original: "look for a person in the office and answer a question"
    tasks: [[find_person_in_room, [office]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, reorder, relative], text: "In the office, please look for a person and then answer a question that they ask you."}
      - {level: 3, styles: [question], text: "can you find a person in the office and answer a question?"}
  - grammar: thesis
    arena: leipzig_2016
    original: "navigate to the bathroom, look for a person and tell the time"
    tasks: [[find_person_in_room, [bathroom]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly navigate to the bathroom, look for a person, and tell them the time."}
      - {level: 3, styles: [split, punctuation], text: "Go to the bathroom... find a person. Tell the time."}
  - grammar: thesis
    arena: leipzig_2016
    original: "look for the calling person in the bathroom and follow her"
    tasks: [[update_object_location, [man_call, bathroom]], [get_object, [man_call]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please look for the person who is calling in the bathroom and follow her."}
      - {level: 3, styles: [reorder, pronoun, punctuation], text: "the calling person in the bathroom: find her, follow her"}
  - grammar: thesis
    arena: leipzig_2016
    original: "grasp the baby sweets from the sideshelf and take it to me"
    tasks: [[update_object_location, [baby_sweets, sideshelf]], [get_object, [baby_sweets, sideshelf]], [save_position, [current_loc]], [deliver_in_position, [baby_sweets, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would be grateful if you could grasp the baby sweets from the sideshelf and take them to me."}
      - {level: 3, styles: [casual_verb], text: "grab me the baby sweets from the sideshelf"}
  - grammar: thesis
    arena: leipzig_2016
    original: "reach the office and look for the apple"
    tasks: [[update_object_location, [apple, office]], [get_object, [apple, office]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please make your way to the office and, once there, look for the apple."}
      - {level: 3, styles: [casual_verb, question], text: "can you head to the office and search for the apple?"}
  - grammar: thesis
    arena: leipzig_2016
    original: "find the calling person in the office and answer a question"
    tasks: [[find_person_in_room, [man_call, office]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [question, described, relative], text: "Could you find the person who is calling in the office and answer a question from them?"}
      - {level: 3, styles: [split], text: "there's a calling person in the office. find them and answer a question"}
  - grammar: thesis
    arena: leipzig_2016
    original: "grasp the paprika from the living table and deliver it to the dining table"
    tasks: [[update_object_location, [paprika, living_table]], [get_object, [paprika, living_table]], [put_object_in_location, [dining_table, paprika]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please grasp the paprika that is on the living table and deliver it to the dining table."}
      - {level: 3, styles: [casual_verb], text: "take the paprika off the living table, drop it off at the dining table"}
  - grammar: thesis
    arena: leipzig_2016
    original: "get into the bathroom, find a person and follow her to the bathroom"
    tasks: [[update_object_location, [man, bathroom]], [get_object, [man, bathroom]]]
    rewordings:
      - {level: 1, styles: [relative, punctuation], text: "Enter the bathroom, where you are to find a person; then follow her to the bathroom."}
      - {level: 3, styles: [ellipsis], text: "go into the bathroom, find a person, follow her to the bathroom"}
  - grammar: thesis
    arena: leipzig_2016
    original: "find a person in the office and follow her to the corridor"
    tasks: [[update_object_location, [man, office]], [get_object, [man, corridor]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please find a person in the office and follow her until you reach the corridor?"}
      - {level: 3, styles: [pronoun, reorder, contraction], text: "there's a person in the office - find her and follow her to the corridor"}
  - grammar: thesis
    arena: leipzig_2016
    original: "take the apple from the sideshelf and carry it to Taylor which is in the kitchen"
    tasks: [[update_object_location, [apple, sideshelf]], [get_object, [apple, sideshelf]], [find_person_in_room, [taylor, kitchen]], [handover_object, [apple]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the apple from the sideshelf and carry it to Taylor, who is in the kitchen."}
      - {level: 3, styles: [casual_verb], text: "grab the apple off the sideshelf and give it to Taylor in the kitchen"}
  - grammar: thesis
    arena: leipzig_2016
    original: "navigate to the corridor, find a person and speak the name of your team"
    tasks: [[find_person_in_room, [corridor]], [wait_for_user_instruction, [the_name_of_your_team]]]
    rewordings:
      - {level: 1, styles: [reorder, relative], text: "Navigate to the corridor, and once you have found a person who is there, speak the name of your team."}
      - {level: 3, styles: [filler], text: "Um, go to the corridor, find a person and tell them the name of your team."}
  - grammar: thesis
    arena: leipzig_2016
    original: "take the paprika from the bathroom shelf and deliver it to Michael which is in the kitchen"
    tasks: [[update_object_location, [paprika, bathroom_shelf]], [get_object, [paprika, bathroom_shelf]], [find_person_in_room, [michael, kitchen]], [handover_object, [paprika]]]
    rewordings:
      - {level: 1, styles: [pronoun, punctuation], text: "I need you to take the paprika from the bathroom shelf and deliver it to Michael; he is in the kitchen."}
      - {level: 3, styles: [ellipsis, polite], text: "paprika from the bathroom shelf to Michael in the kitchen, please"}
  - grammar: thesis
    arena: leipzig_2016
    original: "find the calling person in the bedroom and follow her to the corridor"
    tasks: [[update_object_location, [man_call, bedroom]], [get_object, [man_call, corridor]]]
    rewordings:
      - {level: 1, styles: [described, relative], text: "Locate the person who is calling in the bedroom, and subsequently follow her to the corridor."}
      - {level: 3, styles: [split], text: "Find the calling person in the bedroom. Follow her to the corridor."}
  - grammar: thesis
    arena: leipzig_2016
    original: "find the calling person in the corridor and tell the date"
    tasks: [[find_person_in_room, [man_call, corridor]], [wait_for_user_instruction, [the_date]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to find the calling person in the corridor and tell them the date?"}
      - {level: 3, styles: [ellipsis, punctuation], text: "find the calling person in the corridor, tell the DATE"}
  - grammar: thesis
    arena: leipzig_2016
    original: "find the calling person in the corridor and speak what day is today"
    tasks: [[find_person_in_room, [man_call, corridor]], [wait_for_user_instruction, [what_day_is_today]]]
    rewordings:
      - {level: 1, styles: [described, relative], text: "Find the person who is calling in the corridor and inform them what day is today."}
      - {level: 3, styles: [ellipsis, contraction, punctuation], text: "calling person in the corridor - find 'em, say what day is today"}
  - grammar: thesis
    arena: leipzig_2016
    original: "get the apple from the cabinet and carry it to the trash bin"
    tasks: [[update_object_location, [apple, cabinet]], [get_object, [apple, cabinet]], [put_object_in_location, [trash_bin, apple]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please retrieve the apple from the cabinet and carry it over to the trash bin."}
      - {level: 3, styles: [casual_verb], text: "grab the apple from the cabinet, take it to the trash bin"}
  - grammar: thesis
    arena: leipzig_2016
    original: "take the baby sweets from the trash bin and carry it to Liam in the office"
    tasks: [[update_object_location, [baby_sweets, trash_bin]], [get_object, [baby_sweets, trash_bin]], [find_person_in_room, [liam, office]], [handover_object, [baby_sweets]]]
    rewordings:
      - {level: 1, styles: [relative], text: "Take the baby sweets from the trash bin and carry them to Liam, who can be found in the office."}
      - {level: 3, styles: [casual_verb, contraction], text: "grab the baby sweets from the trash bin and hand 'em to Liam in the office"}
  - grammar: thesis
    arena: leipzig_2016
    original: "get into the bedroom, look for a person and say the day of the week"
    tasks: [[find_person_in_room, [bedroom]], [wait_for_user_instruction, [the_day_of_the_week]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Upon entering the bedroom, please look for a person and say the day of the week to them."}
      - {level: 3, styles: [ellipsis, punctuation], text: "bedroom: find a person, say the day of the week."}
  - grammar: thesis
    arena: leipzig_2016
    original: "get into the living room and look for the baby sweets"
    tasks: [[update_object_location, [baby_sweets, living_room]], [get_object, [baby_sweets, living_room]]]
    rewordings:
      - {level: 1, styles: [question], text: "Could you go into the living room and look for the baby sweets there?"}
      - {level: 3, styles: [casual_verb], text: "pop into the living room and look for the baby sweets"}
  - grammar: thesis
    arena: leipzig_2016
    original: "look for a person in the kitchen and say your name"
    tasks: [[find_person_in_room, [kitchen]], [wait_for_user_instruction, [your_name]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb, punctuation], text: "Please search for a person in the kitchen and, when you find one, say your name."}
      - {level: 3, styles: [reorder, punctuation], text: "In the kitchen, find a person and say your name, ok?"}
  - grammar: thesis
    arena: leipzig_2016
    original: "navigate to the kitchen, look for a person and say what time is it"
    tasks: [[find_person_in_room, [kitchen]], [wait_for_user_instruction, [what_time_is_it]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to navigate to the kitchen, look for a person there, and say what time is it."}
      - {level: 3, styles: [split, ellipsis], text: "Kitchen. Find a person, say what time is it."}
  - grammar: thesis
    arena: leipzig_2016
    original: "look for the calling person in the bathroom and tell the day of the month"
    tasks: [[find_person_in_room, [man_call, bathroom]], [wait_for_user_instruction, [the_day_of_the_month]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Kindly look for the person who is calling in the bathroom and tell them the day of the month."}
      - {level: 3, styles: [filler, punctuation], text: "find the calling person in the bathroom and tell the day of the month, yeah?"}
  - grammar: thesis
    arena: leipzig_2016
    original: "grasp the cloth from the tv stand and take it to the kitchen table"
    tasks: [[update_object_location, [cloth, tv_stand]], [get_object, [cloth, tv_stand]], [put_object_in_location, [kitchen_table, cloth]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "The cloth on the tv stand should be grasped and then taken to the kitchen table, please."}
      - {level: 3, styles: [casual_verb], text: "take the cloth off the tv stand, put it on the kitchen table"}
  - grammar: thesis
    arena: leipzig_2016
    original: "grasp the baby sweets from the bedside and bring it to Angel at the bathroom"
    tasks: [[update_object_location, [baby_sweets, bedside]], [get_object, [baby_sweets, bedside]], [find_person_in_room, [angel, bathroom]], [handover_object, [baby_sweets]]]
    rewordings:
      - {level: 1, styles: [question, relative], text: "Would you grasp the baby sweets from the bedside and bring them to Angel, who is at the bathroom?"}
      - {level: 3, styles: [casual_verb], text: "grab the baby sweets from the bedside and hand them to Angel at the bathroom"}
  - grammar: thesis
    arena: leipzig_2016
    original: "look for a person in the kitchen and follow her to the living room"
    tasks: [[update_object_location, [man, kitchen]], [get_object, [man, living_room]]]
    rewordings:
      - {level: 1, styles: [reorder, contraction, pronoun], text: "Search the kitchen for a person, and once you've found her, follow her to the living room."}
      - {level: 3, styles: [punctuation], text: "find a person in the kitchen & follow her to the living room"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "tell something about yourself, find Alexander in the desk, and answer a question."
    tasks: [[wait_for_user_instruction, [something_about_yourself]], [find_person_in_room, [alexander, desk]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "First, please tell something about yourself; after that, find Alexander in the desk and answer a question."}
      - {level: 3, styles: [split], text: "Tell something about yourself. Then find Alexander in the desk and answer a question."}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "pick up the bowl from the sink, go to the drawer, and grasp the egg from the cabinet."
    tasks: [[update_object_location, [bowl, sink]], [get_object, [bowl, sink]], [go_to_location, [drawer]], [update_object_location, [egg, cabinet]], [get_object, [egg, cabinet]]]
    rewordings:
      - {level: 1, styles: [question], text: "Would you pick up the bowl from the sink, then proceed to the drawer, and finally grasp the egg from the cabinet?"}
      - {level: 3, styles: [casual_verb], text: "grab the bowl off the sink, head to the drawer, then grab the egg from the cabinet"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "get the bowl from the cabinet, hand it to William in the cabinet, and say a joke."
    tasks: [[update_object_location, [bowl, cabinet]], [get_object, [bowl, cabinet]], [find_person_in_room, [william, cabinet]], [handover_object, [bowl]], [wait_for_user_instruction, [a_joke]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "Please get the bowl from the cabinet and hand it to William, who is in the cabinet; afterwards, say a joke."}
      - {level: 3, styles: [casual_verb, pronoun], text: "get the bowl from the cabinet, give it to William in the cabinet, then tell him a joke"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "navigate to the desk, take the soup, and place it on the kitchen table."
    tasks: [[update_object_location, [soup, desk]], [get_object, [soup, desk]], [put_object_in_location, [kitchen_table, soup]]]
    rewordings:
      - {level: 1, styles: [relative], text: "Navigate to the desk, where you will take the soup, and then place it on the kitchen table."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "go to the desk, grab the soup, put it on the kitchen table"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "look for Daniel in the desk, grasp the soap from the living shelf, and hand it to James in the kitchen table."
    tasks: [[find_person_in_room, [daniel, desk]], [update_object_location, [soap, living_shelf]], [get_object, [soap, living_shelf]], [find_person_in_room, [james, kitchen_table]], [handover_object, [soap]]]
    rewordings:
      - {level: 1, styles: [punctuation], text: "Begin by looking for Daniel in the desk; next, grasp the soap from the living shelf and hand it to James in the kitchen table."}
      - {level: 3, styles: [split, casual_verb], text: "Look for Daniel in the desk. Then grab the soap from the living shelf and give it to James in the kitchen table."}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "get the pumper nickel from the dining table, navigate to the kitchen table, and deliver it to Isabella."
    tasks: [[update_object_location, [pumper_nickel, dining_table]], [get_object, [pumper_nickel, dining_table]], [find_person_in_room, [isabella, kitchen_table]], [handover_object, [pumper_nickel]]]
    rewordings:
      - {level: 1, styles: [question], text: "Could you get the pumper nickel from the dining table and, after navigating to the kitchen table, deliver it to Isabella?"}
      - {level: 3, styles: [casual_verb], text: "grab the pumper nickel from the dining table, go to the kitchen table and give it to Isabella"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "take the soap from the trash bin, pick up the plate from the bookcase, and deliver it on the bookcase."
    tasks: [[update_object_location, [soap, trash_bin]], [get_object, [soap, trash_bin]], [update_object_location, [plate, bookcase]], [get_object, [plate, bookcase]], [put_object_in_location, [bookcase, plate]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please take the soap from the trash bin; then pick up the plate from the bookcase and deliver that plate on the bookcase."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "soap from the trash bin first, then pick up the plate from the bookcase and put it on the bookcase"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "navigate to the desk, locate Sophia in the cabinet, and navigate to the bathroom shelf."
    tasks: [[go_to_location, [desk]], [find_person_in_room, [sophia, cabinet]], [go_to_location, [bathroom_shelf]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly navigate to the desk, locate Sophia in the cabinet, and subsequently make your way to the bathroom shelf."}
      - {level: 3, styles: [casual_verb], text: "go to the desk, find Sophia in the cabinet, then head to the bathroom shelf"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "tell the time, tell the time, and go to the desk."
    tasks: [[wait_for_user_instruction, [the_time]], [wait_for_user_instruction, [the_time]], [go_to_location, [desk]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell the time, then tell the time once more, and afterwards go to the desk."}
      - {level: 3, styles: [split, punctuation], text: "tell the time. tell the time again! then go to the desk"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "look for Alfred in the living table, grasp the shampoo from the cabinet, and place it on the desk."
    tasks: [[find_person_in_room, [alfred, living_table]], [update_object_location, [shampoo, cabinet]], [get_object, [shampoo, cabinet]], [put_object_in_location, [desk, shampoo]]]
    rewordings:
      - {level: 1, styles: [polite, contraction], text: "I'd like you to look for Alfred in the living table, then grasp the shampoo from the cabinet and place it on the desk."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "find Alfred in the living table, grab the shampoo from the cabinet, put it on the desk"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "take the shampoo from the cabinet, put it on the tv stand, and locate Emma in the desk."
    tasks: [[update_object_location, [shampoo, cabinet]], [get_object, [shampoo, cabinet]], [put_object_in_location, [tv_stand, shampoo]], [find_person_in_room, [emma, desk]]]
    rewordings:
      - {level: 1, styles: [question], text: "Would you take the shampoo from the cabinet and put it on the tv stand, and then locate Emma in the desk?"}
      - {level: 3, styles: [ellipsis], text: "shampoo from the cabinet onto the tv stand, then find Emma in the desk"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "locate James in the desk, look for Noah in the tv stand, and answer a question."
    tasks: [[find_person_in_room, [james, desk]], [find_person_in_room, [noah, tv_stand]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [pronoun], text: "First locate James in the desk, then look for Noah in the tv stand, and finally answer a question he asks you."}
      - {level: 3, styles: [ellipsis], text: "find James in the desk, then Noah in the tv stand, and answer a question"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "grasp the sponge from the cabinet, pick up the egg from the drawer, and say a joke."
    tasks: [[update_object_location, [sponge, cabinet]], [get_object, [sponge, cabinet]], [update_object_location, [egg, drawer]], [get_object, [egg, drawer]], [wait_for_user_instruction, [a_joke]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please grasp the sponge from the cabinet, then pick up the egg from the drawer, and finally say a joke."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the sponge from the cabinet and the egg from the drawer, then tell a joke"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "go to the drawer, locate Mason in the living table, and pick up the choco syrup from the bar."
    tasks: [[go_to_location, [drawer]], [find_person_in_room, [mason, living_table]], [update_object_location, [choco_syrup, bar]], [get_object, [choco_syrup, bar]]]
    rewordings:
      - {level: 1, styles: [punctuation], text: "Go to the drawer; after that, locate Mason in the living table, and then pick up the choco syrup from the bar."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "head to the drawer, find Mason in the living table, grab the choco syrup from the bar"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "tell the day of the month, locate Mason in the sink, and grasp the coke from the bar."
    tasks: [[wait_for_user_instruction, [the_day_of_the_month]], [find_person_in_room, [mason, sink]], [update_object_location, [coke, bar]], [get_object, [coke, bar]]]
    rewordings:
      - {level: 1, styles: [question], text: "Could you tell the day of the month, then locate Mason in the sink, and subsequently grasp the coke from the bar?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "say the day of the month, find Mason in the sink, grab the coke from the bar"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "tell the day of the month, get the tea from the cupboard, and hand it to Taylor in the bed."
    tasks: [[wait_for_user_instruction, [the_day_of_the_month]], [update_object_location, [tea, cupboard]], [get_object, [tea, cupboard]], [find_person_in_room, [taylor, bed]], [handover_object, [tea]]]
    rewordings:
      - {level: 1, styles: [relative, punctuation], text: "Begin by telling the day of the month; then get the tea from the cupboard and hand it to Taylor, who is in the bed."}
      - {level: 3, styles: [casual_verb], text: "tell the day of the month, then grab the tea from the cupboard and give it to Taylor in the bed"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "tell the time, get the pretzels from the cupboard, hand it to me, and answer a question."
    tasks: [[wait_for_user_instruction, [the_time]], [update_object_location, [pretzels, cupboard]], [get_object, [pretzels, cupboard]], [save_position, [current_loc]], [deliver_in_position, [pretzels, current_loc]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell the time, then get the pretzels from the cupboard and hand them to me, and after that answer a question."}
      - {level: 3, styles: [casual_verb, reorder], text: "tell the time, bring me the pretzels from the cupboard, then answer a question"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "grasp the coke from the sideshelf, give it to me, and navigate to the trash bin."
    tasks: [[update_object_location, [coke, sideshelf]], [get_object, [coke, sideshelf]], [save_position, [current_loc]], [deliver_in_position, [coke, current_loc]], [go_to_location, [trash_bin]]]
    rewordings:
      - {level: 1, styles: [question], text: "Would you grasp the coke from the sideshelf, give it to me, and then navigate to the trash bin?"}
      - {level: 3, styles: [filler, casual_verb], text: "uh, grab me the coke from the sideshelf, then go to the trash bin"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "pick up the soup from the trash bin, take the beer from the trash bin, and deliver it on the bookcase."
    tasks: [[update_object_location, [soup, trash_bin]], [get_object, [soup, trash_bin]], [update_object_location, [beer, trash_bin]], [get_object, [beer, trash_bin]], [put_object_in_location, [bookcase, beer]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please pick up the soup from the trash bin; next, take the beer from the trash bin and deliver it on the bookcase."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the soup from the trash bin, then the beer from the trash bin, and drop the beer on the bookcase"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "take the bowl from the tv stand, pick up the pringles from the bar, hand it to Anna in the kitchen table, and answer a question."
    tasks: [[update_object_location, [bowl, tv_stand]], [get_object, [bowl, tv_stand]], [update_object_location, [pringles, bar]], [get_object, [pringles, bar]], [find_person_in_room, [anna, kitchen_table]], [handover_object, [pringles]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [relative, punctuation], text: "Take the bowl from the tv stand and pick up the pringles from the bar; then hand the pringles to Anna, who is in the kitchen table, and answer a question."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the bowl from the tv stand and the pringles from the bar, give the pringles to Anna in the kitchen table, answer a question"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "say your team's name, grasp the egg from the sink, bring it to me, and answer a question."
    tasks: [[wait_for_user_instruction, [your_teams_name]], [update_object_location, [egg, sink]], [get_object, [egg, sink]], [save_position, [current_loc]], [deliver_in_position, [egg, current_loc]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please say your team's name, then grasp the egg from the sink, bring it to me, and answer a question."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "say your team's name, bring me the egg from the sink, answer a question"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "take the soap from the bedside, locate Charlotte in the desk, and look for William in the sink."
    tasks: [[update_object_location, [soap, bedside]], [get_object, [soap, bedside]], [find_person_in_room, [charlotte, desk]], [find_person_in_room, [william, sink]]]
    rewordings:
      - {level: 1, styles: [punctuation], text: "Take the soap from the bedside; then locate Charlotte in the desk, and thereafter look for William in the sink."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the soap from the bedside, find Charlotte in the desk, then William in the sink"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "tell your team's affiliation, grasp the pretzels from the drawer, and deliver it on the kitchen table."
    tasks: [[wait_for_user_instruction, [your_teams_affiliation]], [update_object_location, [pretzels, drawer]], [get_object, [pretzels, drawer]], [put_object_in_location, [kitchen_table, pretzels]]]
    rewordings:
      - {level: 1, styles: [question], text: "Could you tell your team's affiliation and then grasp the pretzels from the drawer and deliver them on the kitchen table?"}
      - {level: 3, styles: [casual_verb, contraction], text: "tell your team's affiliation, then take the pretzels out of the drawer and drop 'em on the kitchen table"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "navigate to the living table, pick up the tray from the drawer, hand it to Angel in the dining table, and answer a question."
    tasks: [[go_to_location, [living_table]], [update_object_location, [tray, drawer]], [get_object, [tray, drawer]], [find_person_in_room, [angel, dining_table]], [handover_object, [tray]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [relative, punctuation], text: "Navigate to the living table; afterwards pick up the tray from the drawer and hand it to Angel, who is in the dining table, before answering a question."}
      - {level: 3, styles: [split, casual_verb], text: "go to the living table. grab the tray from the drawer, give it to Angel in the dining table, then answer a question"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "tell the time, tell the day of the week, and tell your team's country."
    tasks: [[wait_for_user_instruction, [the_time]], [wait_for_user_instruction, [the_day_of_the_week]], [wait_for_user_instruction, [your_teams_country]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "Please tell the time, followed by the day of the week, and finally your team's country."}
      - {level: 3, styles: [ellipsis, question], text: "can you tell the time, the day of the week and your team's country?"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "go to the kitchen table, say your team's name, and tell what day is tomorrow."
    tasks: [[go_to_location, [kitchen_table]], [wait_for_user_instruction, [your_teams_name]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [punctuation], text: "Go to the kitchen table and, once there, say your team's name and tell what day is tomorrow."}
      - {level: 3, styles: [casual_verb], text: "head to the kitchen table, say your team's name, then tell what day is tomorrow"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "take the soup from the sink, say the time, and go to the bedside."
    tasks: [[update_object_location, [soup, sink]], [get_object, [soup, sink]], [wait_for_user_instruction, [the_time]], [go_to_location, [bedside]]]
    rewordings:
      - {level: 1, styles: [question], text: "Would you take the soup from the sink, say the time, and then go to the bedside?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab the soup off the sink, say the time, head to the bedside"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "say your team's affiliation, tell a joke, and get the pretzels from the living table."
    tasks: [[wait_for_user_instruction, [your_teams_affiliation]], [wait_for_user_instruction, [a_joke]], [update_object_location, [pretzels, living_table]], [get_object, [pretzels, living_table]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Say your team's affiliation and tell a joke; after that, kindly get the pretzels from the living table."}
      - {level: 3, styles: [casual_verb, filler], text: "so, say your team's affiliation, tell a joke, then grab the pretzels from the living table"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "go to the sideshelf, get the soup from the trash bin, deliver it to Emma in the living table, and answer a question."
    tasks: [[go_to_location, [sideshelf]], [update_object_location, [soup, trash_bin]], [get_object, [soup, trash_bin]], [find_person_in_room, [emma, living_table]], [handover_object, [soup]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the sideshelf, then get the soup from the trash bin and deliver it to Emma, who is in the living table, and answer a question."}
      - {level: 3, styles: [casual_verb, split], text: "go to the sideshelf, grab the soup from the trash bin, give it to Emma in the living table. then answer a question"}
  - grammar: 2016-cat1
    arena: leipzig_2016
    original: "pick up the soup from the cupboard, take the tea from the bookcase, bring it to me, and answer a question."
    tasks: [[update_object_location, [soup, cupboard]], [get_object, [soup, cupboard]], [update_object_location, [tea, bookcase]], [get_object, [tea, bookcase]], [save_position, [current_loc]], [deliver_in_position, [tea, current_loc]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [punctuation], text: "Pick up the soup from the cupboard and take the tea from the bookcase; then bring the tea to me and answer a question."}
      - {level: 3, styles: [casual_verb], text: "pick up the soup from the cupboard, then bring me the tea from the bookcase and answer a question"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "answer the quiz of the waving person in the living room"
    structure: answerToGestPrsInRoom
    tasks: [[find_person_in_room, [man, living_room, waving]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please answer the quiz posed by the person who is waving in the living room."}
      - {level: 2, styles: [reorder, contraction, question], text: "In the living room there's a waving person - could you answer their quiz?"}
      - {level: 3, styles: [reorder], text: "answer the waving person's quiz in the living room"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "bring me a pringles from the bathroom shelf"
    structure: bringMeObjFromPlcmt
    tasks: [[update_object_location, [pringles, bathroom_shelf]], [get_object, [pringles, bathroom_shelf]], [save_position, [current_loc]], [deliver_in_position, [pringles, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to bring me a pringles from the bathroom shelf?"}
      - {level: 2, styles: [reorder, polite], text: "From the bathroom shelf, bring me a pringles, please."}
      - {level: 3, styles: [casual_verb], text: "grab me some pringles off the bathroom shelf"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell me how many people in the office are wearing red blouses"
    structure: countClothPrsInRoom
    tasks: [[count_people, [office, red, blouse]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Could you please count the people in the office who are wearing red blouses and tell me how many there are?"}
      - {level: 2, styles: [question, split], text: "How many people in the office are wearing red blouses? Tell me."}
      - {level: 3, styles: [ellipsis, question, punctuation], text: "people in the office wearing red blouses - how many??"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell me how many drinks there are on the bookcase"
    structure: countObjOnPlcmt
    tasks: [[count_objects, [drinks, bookcase]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to count the drinks on the bookcase and then report to me how many there are."}
      - {level: 2, styles: [question], text: "Can you tell me how many drinks are on the bookcase?"}
      - {level: 3, styles: [ellipsis, question], text: "how many drinks on the bookcase?"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell me how many persons pointing to the right are in the bedroom"
    structure: countPrsInRoom
    tasks: [[count_people, [bedroom, pointing_right]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please determine how many persons pointing to the right are present in the bedroom, and tell me."}
      - {level: 2, styles: [reorder, question, split], text: "In the bedroom, how many persons are pointing to the right? Let me know."}
      - {level: 3, styles: [ellipsis, question], text: "how many persons pointing to the right in the bedroom?"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "follow william from the drawer to the living room"
    structure: followNameFromBeacToRoom
    tasks: [[find_person_in_room, [william, drawer]], [follow_person, [william, living_room]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please locate William at the drawer and follow him all the way from there to the living room."}
      - {level: 2, styles: [contraction, pronoun, punctuation], text: "William's at the drawer; follow him from the drawer to the living room."}
      - {level: 3, styles: [punctuation], text: "Follow william from the drawer over to the living room!"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "follow the lying person at the drawer"
    structure: followPrsAtLoc
    tasks: [[find_person_in_room, [man, drawer, lying]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Kindly follow the person who is lying at the drawer."}
      - {level: 2, styles: [contraction, question, punctuation], text: "There's a lying person at the drawer; could you follow them?"}
      - {level: 3, styles: [casual_verb], text: "go follow the lying person by the drawer"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "escort the person wearing a orange t shirt from the sink to the living room"
    structure: guideClothPrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, sink, orange, t_shirt]], [guide_person, [man, living_room]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please escort the person who is wearing an orange t shirt from the sink to the living room."}
      - {level: 2, styles: [reorder, split, contraction], text: "At the sink there's a person wearing an orange t shirt. Escort them to the living room."}
      - {level: 3, styles: [casual_verb, described], text: "take the person in the orange t shirt from the sink to the living room"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "lead mason from the cupboard to the bathroom"
    structure: guideNameFromBeacToBeac
    tasks: [[find_person_in_room, [mason, cupboard]], [guide_person, [mason, bathroom]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please lead Mason from the cupboard to the bathroom?"}
      - {level: 2, styles: [pronoun, punctuation], text: "Mason is at the cupboard; lead him to the bathroom."}
      - {level: 3, styles: [casual_verb], text: "take mason from the cupboard to the bathroom"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "lead the person raising their left arm from the bathroom shelf to the sideshelf"
    structure: guidePrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, bathroom_shelf, raising_left_arm]], [guide_person, [man, sideshelf]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please lead the person who is raising their left arm from the bathroom shelf to the sideshelf."}
      - {level: 2, styles: [reorder, question, punctuation], text: "The person raising their left arm at the bathroom shelf - could you lead them over to the sideshelf?"}
      - {level: 3, styles: [casual_verb], text: "take the person raising their left arm from the bathroom shelf to the sideshelf"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "meet ava at the sink then look for them in the bathroom"
    structure: meetNameAtLocThenFindInRm
    tasks: [[meet_person, [ava, sink]], [find_person_in_room, [ava, bathroom]]]
    rewordings:
      - {level: 1, styles: [pronoun, punctuation], text: "First, meet Ava at the sink; afterwards, look for her in the bathroom."}
      - {level: 2, styles: [casual_verb, pronoun], text: "Go meet ava at the sink, and then search for her in the bathroom."}
      - {level: 3, styles: [split, pronoun], text: "meet ava at the sink. then find her in the bathroom"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell your teams country to the person pointing to the left in the office"
    structure: talkInfoToGestPrsInRoom
    tasks: [[find_person_in_room, [man, office, pointing_left]], [wait_for_user_instruction, [your_teams_country]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "Please go to the person pointing to the left in the office and tell them your teams country."}
      - {level: 2, styles: [reorder, punctuation], text: "The person pointing to the left in the office - tell them your teams country."}
      - {level: 3, styles: [ellipsis, contraction, punctuation], text: "in the office, person pointing to the left: tell 'em your teams country"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell me what is the lightest drink on the cabinet"
    structure: tellCatPropOnPlcmt
    tasks: [[tell_extreme_object, [lightest, cabinet, drinks]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me which is the lightest drink on the cabinet?"}
      - {level: 2, styles: [reorder, contraction, question, split], text: "On the cabinet, what's the lightest drink? Tell me."}
      - {level: 3, styles: [contraction, question], text: "what's the lightest drink on the cabinet?"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell me what is the smallest object on the sideshelf"
    structure: tellObjPropOnPlcmt
    tasks: [[tell_extreme_object, [smallest, sideshelf]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to tell me what the smallest object on the sideshelf is."}
      - {level: 2, styles: [reorder], text: "Look at the sideshelf and tell me which is the smallest object there."}
      - {level: 3, styles: [ellipsis, question], text: "smallest object on the sideshelf?"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell the pose of the person at the bar to the person at the desk"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [[tell_person_info, [pose, bar, desk]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please determine the pose of the person at the bar and then tell it to the person at the desk."}
      - {level: 2, styles: [casual_verb], text: "Check the pose of the person at the bar, then go tell the person at the desk."}
      - {level: 3, styles: [reorder], text: "tell the person at the desk the pose of the person at the bar"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "tell me the name of the person in the kitchen"
    structure: tellPrsInfoInLoc
    tasks: [[tell_person_info, [name, kitchen]]]
    rewordings:
      - {level: 1, styles: [question], text: "Could you find out the name of the person in the kitchen and tell it to me?"}
      - {level: 2, styles: [contraction, question, split, punctuation], text: "There's a person in the kitchen - what's their name? Tell me."}
      - {level: 3, styles: [contraction, question, ellipsis, polite], text: "who's the person in the kitchen? name please"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "take a toiletry from the drawer and deliver it to me"
    structure: takeObjFromPlcmt+deliverObjToMe
    tasks: [[update_object_location, [toiletries, drawer]], [get_object, [toiletries, drawer]], [save_position, [current_loc]], [deliver_in_position, [toiletries, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly take a toiletry out of the drawer and deliver it to me?"}
      - {level: 2, styles: [casual_verb], text: "Grab a toiletry from the drawer and bring it to me."}
      - {level: 3, styles: [ellipsis, polite], text: "toiletry from the drawer, to me pls"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "fetch a coconut milk from the sink and deliver it to emily in the living room"
    structure: takeObjFromPlcmt+deliverObjToNameAtBeac
    tasks: [[update_object_location, [coconut_milk, sink]], [get_object, [coconut_milk, sink]], [find_person_in_room, [emily, living_room]], [handover_object, [coconut_milk]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please fetch a coconut milk from the sink and deliver it to Emily, who is in the living room."}
      - {level: 2, styles: [pronoun, contraction, punctuation], text: "Fetch a coconut milk from the sink, then give it to Emily; she's in the living room."}
      - {level: 3, styles: [casual_verb], text: "grab a coconut milk off the sink and hand it to emily in the living room"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "grasp a paprika from the bookcase and deliver it to the person pointing to the right in the kitchen"
    structure: takeObjFromPlcmt+deliverObjToPrsInRoom
    tasks: [[update_object_location, [paprika, bookcase]], [get_object, [paprika, bookcase]], [find_person_in_room, [man, kitchen, pointing_right]], [handover_object, [paprika]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly grasp a paprika from the bookcase and deliver it to the person who is pointing to the right in the kitchen."}
      - {level: 2, styles: [split], text: "Get a paprika from the bookcase. Then deliver it to the person pointing to the right in the kitchen."}
      - {level: 3, styles: [casual_verb], text: "grab a paprika off the bookcase and hand it to the person pointing to the right in the kitchen"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "grasp a pumper nickel from the bedside and put it on the living table"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [[update_object_location, [pumper_nickel, bedside]], [get_object, [pumper_nickel, bedside]], [put_object_in_location, [living_table, pumper_nickel]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please grasp a pumper nickel from the bedside and place it on the living table?"}
      - {level: 2, styles: [question, punctuation], text: "Could you take a pumper nickel from the bedside... and put it on the living table?"}
      - {level: 3, styles: [casual_verb], text: "pick up a pumper nickel from the bedside, put it on the living table"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "fetch a candy from the living table and throw it in the trash"
    structure: takeObjFromPlcmt+putObjInTrash
    tasks: [[update_object_location, [candies, living_table]], [get_object, [candies, living_table]], [put_object_in_location, [trash_bin, candies]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please fetch a candy from the living table and dispose of it by throwing it in the trash."}
      - {level: 2, styles: [casual_verb], text: "Get a candy from the living table and toss it in the trash."}
      - {level: 3, styles: [casual_verb], text: "take a candy off the living table and throw it in the trash"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "look for a plate in the kitchen then grasp it and deliver it to me"
    structure: findObjInRoom+takeObj+deliverObjToMe
    tasks: [[update_object_location, [plate, kitchen]], [get_object, [plate, kitchen]], [save_position, [current_loc]], [deliver_in_position, [plate, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please look for a plate in the kitchen; once you have found it, grasp it and deliver it to me."}
      - {level: 2, styles: [question, casual_verb], text: "Can you find a plate in the kitchen, pick it up and bring it to me?"}
      - {level: 3, styles: [ellipsis, casual_verb, punctuation], text: "kitchen: find a plate, grab it, bring it to me"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "look for an apple in the corridor then grasp it and deliver it to taylor in the bedroom"
    structure: findObjInRoom+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [apple, corridor]], [get_object, [apple, corridor]], [find_person_in_room, [taylor, bedroom]], [handover_object, [apple]]]
    rewordings:
      - {level: 1, styles: [casual_verb, reorder, relative], text: "Search the corridor for an apple, and after you have grasped it, deliver it to Taylor, who is in the bedroom."}
      - {level: 2, styles: [casual_verb], text: "Look for an apple in the corridor, grab it, and then bring it to Taylor in the bedroom."}
      - {level: 3, styles: [ellipsis, punctuation], text: "apple in the corridor - grab it and give it to taylor in the bedroom"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "look for a snack in the office then fetch it and throw it in the trash"
    structure: findObjInRoom+takeObj+putObjInTrash
    tasks: [[update_object_location, [snacks, office]], [get_object, [snacks, office]], [put_object_in_location, [trash_bin, snacks]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please look for a snack in the office, fetch it, and then throw it in the trash."}
      - {level: 2, styles: [reorder, punctuation], text: "There should be a snack in the office; find it, fetch it and throw it in the trash."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "find a snack in the office, grab it, toss it in the trash"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "salute emma in the bedroom and answer a question"
    structure: greetNameInRm+answerQuestion
    tasks: [[find_person_in_room, [emma, bedroom]], [greet_person, [emma]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go and salute Emma in the bedroom, and then answer a question she asks you."}
      - {level: 2, styles: [contraction, pronoun, punctuation], text: "Salute Emma - she's in the bedroom - and answer a question."}
      - {level: 3, styles: [filler, punctuation], text: "hey, salute emma in the bedroom and answer a question, ok?"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "introduce yourself to ava in the living room and follow them to the tv stand"
    structure: greetNameInRm+followPrsToRoom
    tasks: [[find_person_in_room, [ava, living_room]], [greet_person, [ava]], [follow_person, [ava, tv_stand]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please introduce yourself to Ava, who is in the living room, and then follow her to the tv stand."}
      - {level: 2, styles: [reorder, pronoun], text: "In the living room, introduce yourself to Ava and follow her to the tv stand."}
      - {level: 3, styles: [ellipsis, pronoun], text: "introduce yourself to ava in the living room, follow her to the tv stand"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "salute william in the living room and tell what day is tomorrow"
    structure: greetNameInRm+talkInfo
    tasks: [[find_person_in_room, [william, living_room]], [greet_person, [william]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [question, pronoun], text: "Could you salute William in the living room and then tell him what day is tomorrow?"}
      - {level: 2, styles: [contraction, split, pronoun], text: "William's in the living room. Salute him and tell what day is tomorrow."}
      - {level: 3, styles: [punctuation], text: "salute william in the living room + tell what day is tomorrow"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "locate a standing person in the living room and follow them"
    structure: findPrsInRoom+followPrs
    tasks: [[find_person_in_room, [man, living_room, standing]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please locate a person who is standing in the living room and follow them."}
      - {level: 2, styles: [question, punctuation], text: "Find a standing person in the living room and follow them, would you?"}
      - {level: 3, styles: [ellipsis, contraction, punctuation], text: "standing person in the living room - follow 'em"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "look for a person pointing to the right in the office and take them to the dining table"
    structure: findPrsInRoom+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, office, pointing_right]], [guide_person, [man, dining_table]]]
    rewordings:
      - {level: 1, styles: [reorder, polite], text: "In the office, please look for a person pointing to the right and take them to the dining table."}
      - {level: 2, styles: [question], text: "Can you look for a person pointing to the right in the office and bring them to the dining table?"}
      - {level: 3, styles: [ellipsis], text: "find a person pointing to the right in the office, take them to the dining table"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "locate a sitting person in the kitchen and tell something about yourself"
    structure: findPrsInRoom+talkInfo
    tasks: [[find_person_in_room, [man, kitchen, sitting]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please locate a person who is sitting in the kitchen and tell them something about yourself."}
      - {level: 2, styles: [contraction, reorder, punctuation], text: "There's a sitting person in the kitchen; find them and tell something about yourself."}
      - {level: 3, styles: [ellipsis], text: "find the sitting person in the kitchen, tell something about yourself"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "meet robin in the living room and answer a quiz"
    structure: meetPrsAtBeac+answerQuestion
    tasks: [[meet_person, [robin, living_room]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please meet Robin in the living room and, after that, answer a quiz."}
      - {level: 2, styles: [reorder], text: "Go to the living room to meet Robin, then answer a quiz."}
      - {level: 3, styles: [punctuation], text: "meet robin in the living room & answer a quiz"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "meet taylor in the kitchen and follow them to the bar"
    structure: meetPrsAtBeac+followPrsToRoom
    tasks: [[meet_person, [taylor, kitchen]], [follow_person, [taylor, bar]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please meet Taylor in the kitchen and follow them to the bar?"}
      - {level: 2, styles: [split], text: "Meet Taylor in the kitchen. After that, follow them to the bar."}
      - {level: 3, styles: [casual_verb], text: "meet taylor in the kitchen and tag along with them to the bar"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "meet liam in the bedroom and take them to the office"
    structure: meetPrsAtBeac+guidePrsToBeacon
    tasks: [[meet_person, [liam, bedroom]], [guide_person, [liam, office]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please meet Liam in the bedroom and then escort him to the office."}
      - {level: 2, styles: [contraction, pronoun, reorder, punctuation], text: "Liam's in the bedroom - meet him and take him to the office."}
      - {level: 3, styles: [casual_verb, pronoun], text: "meet liam in the bedroom, walk him to the office"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "salute the person wearing a red shirt in the living room and follow them"
    structure: greetClothDscInRm+followPrs
    tasks: [[find_person_in_room, [man, living_room, red, shirt]], [greet_person, [man]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please salute the person who is wearing a red shirt in the living room, and then follow them."}
      - {level: 2, styles: [reorder], text: "In the living room, salute the person wearing a red shirt and follow them."}
      - {level: 3, styles: [described, contraction, ellipsis], text: "salute the person in the red shirt in the living room, follow 'em"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "say hello to the person wearing a red blouse in the bathroom and guide them to the cabinet"
    structure: greetClothDscInRm+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, bathroom, red, blouse]], [greet_person, [man]], [guide_person, [man, cabinet]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly say hello to the person who is wearing a red blouse in the bathroom, and guide them to the cabinet."}
      - {level: 2, styles: [split, contraction, ellipsis], text: "There's a person wearing a red blouse in the bathroom. Say hello and guide them to the cabinet."}
      - {level: 3, styles: [casual_verb, described], text: "say hi to the person in the red blouse in the bathroom and take them to the cabinet"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "say hello to the person wearing a gray sweater in the kitchen and say the time"
    structure: greetClothDscInRm+talkInfo
    tasks: [[find_person_in_room, [man, kitchen, gray, sweater]], [greet_person, [man]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please say hello to the person who is wearing a gray sweater in the kitchen and then say the time to them."}
      - {level: 2, styles: [question], text: "Could you greet the person wearing a gray sweater in the kitchen and tell them the time?"}
      - {level: 3, styles: [casual_verb, described], text: "say hi to the person in the gray sweater in the kitchen, then tell the time"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "navigate to the bed then find a plate and take it and deliver it to the person pointing to the left in the corridor"
    structure: goToLoc+findObj+takeObj+deliverObjToPrsInRoom
    tasks: [[update_object_location, [plate, bed]], [get_object, [plate, bed]], [find_person_in_room, [man, corridor, pointing_left]], [handover_object, [plate]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please navigate to the bed, find a plate there, take it, and deliver it to the person who is pointing to the left in the corridor."}
      - {level: 2, styles: [split], text: "Go to the bed and find a plate. Take it and give it to the person pointing to the left in the corridor."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "head to the bed, grab a plate, hand it to the person pointing to the left in the corridor"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "navigate to the living room then find a tea and get it and place it on the sink"
    structure: goToLoc+findObj+takeObj+placeObjOnPlcmt
    tasks: [[update_object_location, [tea, living_room]], [get_object, [tea, living_room]], [put_object_in_location, [sink, tea]]]
    rewordings:
      - {level: 1, styles: [relative], text: "Proceed to the living room, where you should find a tea, get it, and place it on the sink."}
      - {level: 2, styles: [question, casual_verb], text: "Could you go to the living room, find a tea, grab it and put it on the sink?"}
      - {level: 3, styles: [ellipsis, casual_verb, punctuation], text: "living room - grab a tea and put it on the sink"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "navigate to the kitchen table then locate a tray and get it and give it to michael in the bedroom"
    structure: goToLoc+findObj+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [tray, kitchen_table]], [get_object, [tray, kitchen_table]], [find_person_in_room, [michael, bedroom]], [handover_object, [tray]]]
    rewordings:
      - {level: 1, styles: [relative], text: "First navigate to the kitchen table, then locate a tray, get it, and give it to Michael, who is in the bedroom."}
      - {level: 2, styles: [pronoun, contraction, punctuation], text: "Go to the kitchen table, find a tray and bring it to Michael - he's in the bedroom."}
      - {level: 3, styles: [ellipsis, polite], text: "tray from the kitchen table to michael in the bedroom pls"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "go to the corridor then look for the person raising their left arm and answer a quiz"
    structure: goToLoc+findPrs+answerQuestion
    tasks: [[find_person_in_room, [man, corridor, raising_left_arm]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please go to the corridor, look for the person who is raising their left arm, and answer a quiz for them."}
      - {level: 2, styles: [casual_verb, split], text: "Head to the corridor. There, find the person raising their left arm and answer a quiz."}
      - {level: 3, styles: [ellipsis], text: "in the corridor find the person raising their left arm and answer a quiz"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "navigate to the kitchen then find the person raising their left arm and follow them to the bathroom"
    structure: goToLoc+findPrs+followPrsToRoom
    tasks: [[find_person_in_room, [man, kitchen, raising_left_arm]], [follow_person, [man, bathroom]]]
    rewordings:
      - {level: 1, styles: [relative, described, punctuation], text: "Navigate to the kitchen and, once there, find the person who is raising their left arm; then follow them to the bathroom."}
      - {level: 2, styles: [question], text: "Could you go to the kitchen, find the person raising their left arm, and follow them to the bathroom?"}
      - {level: 3, styles: [filler, contraction], text: "go to the kitchen, um, find the person raising their left arm and follow 'em to the bathroom"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "go to the drawer then locate the standing person and tell the day of the week"
    structure: goToLoc+findPrs+talkInfo
    tasks: [[find_person_in_room, [man, drawer, standing]], [wait_for_user_instruction, [the_day_of_the_week]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please go to the drawer, locate the person who is standing there, and tell them the day of the week."}
      - {level: 2, styles: [reorder, ellipsis], text: "At the drawer, find the standing person and tell them the day of the week."}
      - {level: 3, styles: [ellipsis], text: "go to the drawer, find the standing person, say the day of the week"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "navigate to the sink then meet daniel and follow them"
    structure: goToLoc+meetName+followPrs
    tasks: [[meet_person, [daniel, sink]], [follow_person, [daniel]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please navigate to the sink, meet Daniel there, and follow him."}
      - {level: 2, styles: [pronoun], text: "Go over to the sink to meet Daniel, then follow him."}
      - {level: 3, styles: [ellipsis, pronoun, punctuation], text: "sink - meet daniel, follow him"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "navigate to the kitchen then meet emma and escort them to the cupboard"
    structure: goToLoc+meetName+guidePrsToBeacon
    tasks: [[meet_person, [emma, kitchen]], [guide_person, [emma, cupboard]]]
    rewordings:
      - {level: 1, styles: [question, pronoun], text: "Would you navigate to the kitchen, meet Emma, and escort her to the cupboard?"}
      - {level: 2, styles: [split, pronoun], text: "Go to the kitchen and meet Emma. Then escort her to the cupboard."}
      - {level: 3, styles: [casual_verb, pronoun], text: "head to the kitchen, meet emma and take her to the cupboard"}
  - grammar: gpsr2024
    arena: leipzig_2016
    original: "go to the sink then meet liam and answer a question"
    structure: goToLoc+meetName+answerQuestion
    tasks: [[meet_person, [liam, sink]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to go to the sink, where you will meet Liam, and then answer a question."}
      - {level: 2, styles: [question, pronoun], text: "Can you go to the sink, meet Liam and answer a question from him?"}
      - {level: 3, styles: [ellipsis], text: "go to the sink, meet liam, answer a question"}
