# Third held-out set: hand-written rewordings of generated commands (the thesis grammar,
# 2016 Category I, the 2024-2026 set) in the evaluation's unseen arena, with the task list of
# the command each rewords. Levels follow the 2026 rule: 1 the most formal or complex, 3 the
# simplest and most natural. Thesis and Category I commands have two rewordings (levels 1
# and 3), the 2024-2026 commands three. Entities keep the original's words; the task list
# is copied unchanged from the generated command.
items:
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the living room, look for a person and follow her"
    tasks: [[update_object_location, [man, living_room]], [get_object, [man]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Would you please navigate to the living room and look for a person there. Once you have found her, follow her."}
      - {level: 3, styles: [casual_verb, filler], text: "Head over to the living room, look for a person and just follow her."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "reach the hallway and find the cereal bowl"
    tasks: [[update_object_location, [cereal_bowl, hallway]], [get_object, [cereal_bowl, hallway]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Could you please make your way to the hallway and find the cereal bowl, which should be in there?"}
      - {level: 3, styles: [casual_verb], text: "Pop over to the hallway and track down the cereal bowl."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the living room and tell the time"
    tasks: [[find_person_in_room, [man_call, living_room]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "I would like you to find the person who is calling in the living room and tell them the time."}
      - {level: 3, styles: [contraction, split], text: "There's a calling person in the living room. Find them and tell them the time."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the cereal bowl from the waste bin and take it to me"
    tasks: [[update_object_location, [cereal_bowl, waste_bin]], [get_object, [cereal_bowl, waste_bin]], [save_position, [current_loc]], [deliver_in_position, [cereal_bowl, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please grasp the cereal bowl that is in the waste bin and take it to me."}
      - {level: 3, styles: [casual_verb, filler, punctuation], text: "Grab the cereal bowl out of the waste bin and bring it over to me, 'kay?"}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the lemon from the writing desk and take it to the writing desk"
    tasks: [[update_object_location, [lemon, writing_desk]], [get_object, [lemon, writing_desk]], [put_object_in_location, [writing_desk, lemon]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "After taking the lemon from the writing desk, kindly take it to the writing desk."}
      - {level: 3, styles: [casual_verb], text: "Pick up the lemon from the writing desk and drop it off at the writing desk."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the peach from the writing desk and take it to the breakfast table"
    tasks: [[update_object_location, [peach, writing_desk]], [get_object, [peach, writing_desk]], [put_object_in_location, [breakfast_table, peach]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to grasp the peach from the writing desk and take it over to the breakfast table?"}
      - {level: 3, styles: [casual_verb], text: "Grab the peach off the writing desk and bring it to the breakfast table."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a person in the bedroom and speak the time"
    tasks: [[find_person_in_room, [bedroom]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "In the bedroom, please find a person and speak the time to them."}
      - {level: 3, styles: [casual_verb], text: "Go find a person in the bedroom and tell them the time."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the kitchen, find a person and answer a question"
    tasks: [[find_person_in_room, [kitchen]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the kitchen, find a person who is there, and answer a question that they ask you."}
      - {level: 3, styles: [casual_verb, contraction], text: "Head into the kitchen, find a person and answer a question they've got."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the living room, look for a person and say what day is tomorrow"
    tasks: [[find_person_in_room, [living_room]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please navigate to the living room and look for a person. When you find them, say what day is tomorrow."}
      - {level: 3, styles: [filler, casual_verb], text: "So, head to the living room, look for a person and say what day is tomorrow."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the iced tea from the nightstand and deliver it to the pantry"
    tasks: [[update_object_location, [iced_tea, nightstand]], [get_object, [iced_tea, nightstand]], [put_object_in_location, [pantry, iced_tea]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly take the iced tea which is on the nightstand and deliver it to the pantry."}
      - {level: 3, styles: [casual_verb, filler, question], text: "Grab the iced tea off the nightstand and drop it off at the pantry, would ya?"}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the kitchen and look for the detergent"
    tasks: [[update_object_location, [detergent, kitchen]], [get_object, [detergent, kitchen]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you go to the kitchen and look for the detergent, please?"}
      - {level: 3, styles: [ellipsis, casual_verb, punctuation], text: "Off to the kitchen — search for the detergent."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the hallway, look for a person and speak the day of the week"
    tasks: [[find_person_in_room, [hallway]], [wait_for_user_instruction, [the_day_of_the_week]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would ask you to go to the hallway, look for a person and speak the day of the week to whoever you find."}
      - {level: 3, styles: [casual_verb, contraction], text: "Hop over to the hallway, look for a person, and tell 'em the day of the week."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get into the living room and look for the marker"
    tasks: [[update_object_location, [marker, living_room]], [get_object, [marker, living_room]]]
    rewordings:
      - {level: 1, styles: [reorder, polite, punctuation], text: "The marker needs to be found: please get into the living room and look for it there."}
      - {level: 3, styles: [casual_verb], text: "Go into the living room and hunt for the marker."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "reach the kitchen, look for a person and speak the date"
    tasks: [[find_person_in_room, [kitchen]], [wait_for_user_instruction, [the_date]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Kindly reach the kitchen. There, look for a person and speak the date."}
      - {level: 3, styles: [casual_verb, contraction], text: "Get to the kitchen, find a person and tell 'em the date."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the detergent from the dresser and take it to Lucia at the hallway"
    tasks: [[update_object_location, [detergent, dresser]], [get_object, [detergent, dresser]], [find_person_in_room, [lucia, hallway]], [handover_object, [detergent]]]
    rewordings:
      - {level: 1, styles: [reorder, polite, pronoun, question], text: "Lucia is at the hallway; would you please get the detergent from the dresser and take it to her?"}
      - {level: 3, styles: [casual_verb], text: "Grab the detergent from the dresser and hand it to Lucia at the hallway."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the bedroom and follow her to the kitchen"
    tasks: [[update_object_location, [man_call, bedroom]], [get_object, [man_call, kitchen]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please find the person who is calling in the bedroom, and follow her to the kitchen."}
      - {level: 3, styles: [ellipsis, punctuation], text: "Calling person in the bedroom — find her, follow her to the kitchen."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the kitchen and tell what time is it"
    tasks: [[find_person_in_room, [man_call, kitchen]], [wait_for_user_instruction, [what_time_is_it]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you find the calling person in the kitchen and tell them what time is it?"}
      - {level: 3, styles: [filler, casual_verb], text: "Uh, go find the calling person in the kitchen and tell what time is it."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the lemon from the coffee table and carry it to Omar at the study"
    tasks: [[update_object_location, [lemon, coffee_table]], [get_object, [lemon, coffee_table]], [find_person_in_room, [omar, study]], [handover_object, [lemon]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please get the lemon from the coffee table and carry it to Omar, who is at the study."}
      - {level: 3, styles: [casual_verb, split, contraction, pronoun], text: "Grab the lemon from the coffee table. Omar's at the study, bring it to him."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the popcorn from the writing desk and carry it to Jonas at the living room"
    tasks: [[update_object_location, [popcorn, writing_desk]], [get_object, [popcorn, writing_desk]], [find_person_in_room, [jonas, living_room]], [handover_object, [popcorn]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you mind taking the popcorn from the writing desk and carrying it to Jonas at the living room?"}
      - {level: 3, styles: [casual_verb, punctuation], text: "pick up the popcorn from the writing desk and run it over to jonas at the living room"}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the study, find a person and follow her to the hallway"
    tasks: [[update_object_location, [man, study]], [get_object, [man, hallway]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the study, find a person who is there and follow her to the hallway."}
      - {level: 3, styles: [casual_verb], text: "Head to the study, find a person, follow her to the hallway."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the iced tea from the counter and carry it to Sara in the bedroom"
    tasks: [[update_object_location, [iced_tea, counter]], [get_object, [iced_tea, counter]], [find_person_in_room, [sara, bedroom]], [handover_object, [iced_tea]]]
    rewordings:
      - {level: 1, styles: [reorder, polite, pronoun], text: "Sara is in the bedroom, and I would like you to take the iced tea from the counter and carry it to her."}
      - {level: 3, styles: [casual_verb, question], text: "Could ya grab the iced tea from the counter and bring it to Sara in the bedroom?"}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the detergent from the counter and deliver it to Lucia which is in the living room"
    tasks: [[update_object_location, [detergent, counter]], [get_object, [detergent, counter]], [find_person_in_room, [lucia, living_room]], [handover_object, [detergent]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the detergent from the counter and deliver it to Lucia, who is in the living room."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "Grab the detergent off the counter — Lucia's in the living room, give it to her."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a person in the hallway and say the name of your team"
    tasks: [[find_person_in_room, [hallway]], [wait_for_user_instruction, [the_name_of_your_team]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Might I ask you to look for a person in the hallway and say the name of your team to them?"}
      - {level: 3, styles: [contraction, casual_verb], text: "Find a person in the hallway and tell 'em the name of your team."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a person in the study and tell your name"
    tasks: [[find_person_in_room, [study]], [wait_for_user_instruction, [your_name]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please look for a person in the study. Once you have found them, tell your name."}
      - {level: 3, styles: [filler, casual_verb], text: "Hey, go look for a person in the study and tell your name, okay?"}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a person in the kitchen and follow her to the study"
    tasks: [[update_object_location, [man, kitchen]], [get_object, [man, study]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "In the kitchen, please find a person and then follow her to the study."}
      - {level: 3, styles: [filler, casual_verb], text: "Go find a person in the kitchen and, um, follow her to the study."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the marker from the dresser and carry it to the waste bin"
    tasks: [[update_object_location, [marker, dresser]], [get_object, [marker, dresser]], [put_object_in_location, [waste_bin, marker]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly grasp the marker that is on the dresser and carry it to the waste bin."}
      - {level: 3, styles: [casual_verb], text: "Take the marker off the dresser and drop it in the waste bin."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the lemon from the nightstand and deliver it to me"
    tasks: [[update_object_location, [lemon, nightstand]], [get_object, [lemon, nightstand]], [save_position, [current_loc]], [deliver_in_position, [lemon, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you kindly grasp the lemon from the nightstand and deliver it to me?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab me the lemon from the nightstand."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for the calling person in the living room and follow her"
    tasks: [[update_object_location, [man_call, living_room]], [get_object, [man_call]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please look for the person who is calling in the living room and follow her."}
      - {level: 3, styles: [casual_verb, punctuation], text: "Search for the calling person in the living room... and follow her!"}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a person in the kitchen and follow her"
    tasks: [[update_object_location, [man, kitchen]], [get_object, [man]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please look for a person in the kitchen and then follow her?"}
      - {level: 3, styles: [contraction, punctuation], text: "There's a person in the kitchen — find her and follow her."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get into the bedroom, look for a person and say what day is today"
    tasks: [[find_person_in_room, [bedroom]], [wait_for_user_instruction, [what_day_is_today]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please get into the bedroom, look for a person, and say what day is today to the person you find."}
      - {level: 3, styles: [casual_verb], text: "Pop into the bedroom, find a person, say what day is today."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the sparkling water from the breakfast table, navigate to the armchair, and bring it to Lucia."
    tasks: [[update_object_location, [sparkling_water, breakfast_table]], [get_object, [sparkling_water, breakfast_table]], [find_person_in_room, [lucia, armchair]], [handover_object, [sparkling_water]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please grasp the sparkling water from the breakfast table, then navigate to the armchair and bring it to Lucia, who is there."}
      - {level: 3, styles: [casual_verb], text: "Grab the sparkling water from the breakfast table, head to the armchair and hand it to Lucia."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the pantry, get the stapler, and give it to me."
    tasks: [[update_object_location, [stapler, pantry]], [get_object, [stapler, pantry]], [save_position, [current_loc]], [deliver_in_position, [stapler, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please go to the pantry, get the stapler there, and give it to me?"}
      - {level: 3, styles: [casual_verb], text: "Go to the pantry, grab the stapler and bring it back to me."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the mug from the breakfast table, give it to me, and tell your team's name."
    tasks: [[update_object_location, [mug, breakfast_table]], [get_object, [mug, breakfast_table]], [save_position, [current_loc]], [deliver_in_position, [mug, current_loc]], [wait_for_user_instruction, [your_teams_name]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please get the mug from the breakfast table and give it to me. After that, tell your team's name."}
      - {level: 3, styles: [casual_verb], text: "Grab the mug off the breakfast table, hand it to me, then tell me your team's name."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the stapler from the display cabinet, pick up the granola bar from the pantry, give it to Nora in the bed, and answer a question."
    tasks: [[update_object_location, [stapler, display_cabinet]], [get_object, [stapler, display_cabinet]], [update_object_location, [granola_bar, pantry]], [get_object, [granola_bar, pantry]], [find_person_in_room, [nora, bed]], [handover_object, [granola_bar]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "First, please grasp the stapler from the display cabinet; then pick up the granola bar from the pantry and give it to Nora, who is in the bed; finally, answer a question."}
      - {level: 3, styles: [casual_verb, split, filler], text: "Grab the stapler from the display cabinet. Then pick up the granola bar from the pantry and hand it to Nora in the bed. Oh, and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the pear from the coffee table, tell the time, and go to the storage chest."
    tasks: [[update_object_location, [pear, coffee_table]], [get_object, [pear, coffee_table]], [wait_for_user_instruction, [the_time]], [go_to_location, [storage_chest]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "After you take the pear from the coffee table, please tell the time, and then go to the storage chest."}
      - {level: 3, styles: [casual_verb], text: "Grab the pear off the coffee table, tell the time, then head to the storage chest."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "say what day is today, tell something about yourself, and find Sara in the couch."
    tasks: [[wait_for_user_instruction, [what_day_is_today]], [wait_for_user_instruction, [something_about_yourself]], [find_person_in_room, [sara, couch]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please begin by saying what day is today and telling something about yourself. Afterwards, find Sara in the couch."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "Tell me what day is today and something about yourself, then look for Sara in the couch."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for Mia in the coffee table, look for Sara in the armchair, and answer a question."
    tasks: [[find_person_in_room, [mia, coffee_table]], [find_person_in_room, [sara, armchair]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, question, ellipsis], text: "Could you look for Mia in the coffee table and then for Sara in the armchair, and after that answer a question?"}
      - {level: 3, styles: [split, ellipsis], text: "Find Mia in the coffee table. Then Sara in the armchair. Then answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the refrigerator, find Lucia, and answer a question."
    tasks: [[find_person_in_room, [lucia, refrigerator]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the refrigerator, find Lucia, who should be there, and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Head over to the refrigerator, find Lucia and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the waste bin, navigate to the nightstand, and take the stapler from the breakfast table."
    tasks: [[go_to_location, [waste_bin]], [go_to_location, [nightstand]], [update_object_location, [stapler, breakfast_table]], [get_object, [stapler, breakfast_table]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please go to the waste bin first. Next, navigate to the nightstand, and finally take the stapler from the breakfast table."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Swing by the waste bin, then the nightstand, then grab the stapler from the breakfast table."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the side table, take the saucer, and put it on the coffee table."
    tasks: [[update_object_location, [saucer, side_table]], [get_object, [saucer, side_table]], [put_object_in_location, [coffee_table, saucer]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you go to the side table, take the saucer, and put it on the coffee table, please?"}
      - {level: 3, styles: [casual_verb], text: "Go to the side table, pick up the saucer and set it on the coffee table."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the counter, say what day is tomorrow, and say a joke."
    tasks: [[go_to_location, [counter]], [wait_for_user_instruction, [what_day_is_tomorrow]], [wait_for_user_instruction, [a_joke]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "Once you have gone to the counter, please say what day is tomorrow and then say a joke."}
      - {level: 3, styles: [casual_verb], text: "Head to the counter, say what day is tomorrow, and crack a joke."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the dish soap from the pantry, hand it to Omar in the refrigerator, and pick up the dish soap from the coffee table."
    tasks: [[update_object_location, [dish_soap, pantry]], [get_object, [dish_soap, pantry]], [find_person_in_room, [omar, refrigerator]], [handover_object, [dish_soap]], [update_object_location, [dish_soap, coffee_table]], [get_object, [dish_soap, coffee_table]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "Please get the dish soap from the pantry and hand it to Omar, who is in the refrigerator; after that, pick up the dish soap from the coffee table."}
      - {level: 3, styles: [casual_verb, split], text: "Grab the dish soap from the pantry and give it to Omar in the refrigerator. Then pick up the dish soap from the coffee table too."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the counter, navigate to the coffee table, and go to the display cabinet."
    tasks: [[go_to_location, [counter]], [go_to_location, [coffee_table]], [go_to_location, [display_cabinet]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly go to the counter, then navigate to the coffee table, and finally go to the display cabinet."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "Hit the counter, then the coffee table, then the display cabinet."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the writing desk, get the apple juice, and deliver it on the display cabinet."
    tasks: [[update_object_location, [apple_juice, writing_desk]], [get_object, [apple_juice, writing_desk]], [put_object_in_location, [display_cabinet, apple_juice]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the writing desk, get the apple juice that is there, and deliver it on the display cabinet."}
      - {level: 3, styles: [casual_verb], text: "Go to the writing desk, grab the apple juice and leave it on the display cabinet."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the granola bar from the waste bin, put it on the waste bin, and take the saucer from the display cabinet."
    tasks: [[update_object_location, [granola_bar, waste_bin]], [get_object, [granola_bar, waste_bin]], [put_object_in_location, [waste_bin, granola_bar]], [update_object_location, [saucer, display_cabinet]], [get_object, [saucer, display_cabinet]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please pick up the granola bar from the waste bin and put it on the waste bin. Then take the saucer from the display cabinet."}
      - {level: 3, styles: [casual_verb, punctuation], text: "pick up the granola bar from the waste bin, put it back on the waste bin... then grab the saucer from the display cabinet"}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the pantry, tell a joke, and say a joke."
    tasks: [[go_to_location, [pantry]], [wait_for_user_instruction, [a_joke]], [wait_for_user_instruction, [a_joke]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go to the pantry, tell a joke, and then say a joke as well."}
      - {level: 3, styles: [casual_verb, filler], text: "Head to the pantry and, like, tell a joke, then say a joke."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the milk from the counter, bring it to Jonas in the breakfast table, and say the day of the week."
    tasks: [[update_object_location, [milk, counter]], [get_object, [milk, counter]], [find_person_in_room, [jonas, breakfast_table]], [handover_object, [milk]], [wait_for_user_instruction, [the_day_of_the_week]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please get the milk from the counter, bring it to Jonas, who is in the breakfast table, and say the day of the week."}
      - {level: 3, styles: [casual_verb, split, pronoun], text: "Grab the milk from the counter and take it to Jonas in the breakfast table. Then tell him the day of the week."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the banana from the breakfast table, grasp the pear from the bookshelf, and bring it to Omar in the breakfast table."
    tasks: [[update_object_location, [banana, breakfast_table]], [get_object, [banana, breakfast_table]], [update_object_location, [pear, bookshelf]], [get_object, [pear, bookshelf]], [find_person_in_room, [omar, breakfast_table]], [handover_object, [pear]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please get the banana from the breakfast table. Then grasp the pear from the bookshelf and bring it to Omar in the breakfast table."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "Grab the banana from the breakfast table, then pick up the pear from the bookshelf — Omar's in the breakfast table, give it to him."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the display cabinet, say your team's affiliation, and grasp the notebook from the dresser."
    tasks: [[go_to_location, [display_cabinet]], [wait_for_user_instruction, [your_teams_affiliation]], [update_object_location, [notebook, dresser]], [get_object, [notebook, dresser]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you go to the display cabinet, say your team's affiliation, and then grasp the notebook from the dresser?"}
      - {level: 3, styles: [casual_verb], text: "Head to the display cabinet, say your team's affiliation, then grab the notebook off the dresser."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the cookies from the waste bin, place it on the writing desk, and tell your team's country."
    tasks: [[update_object_location, [cookies, waste_bin]], [get_object, [cookies, waste_bin]], [put_object_in_location, [writing_desk, cookies]], [wait_for_user_instruction, [your_teams_country]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "After you pick up the cookies from the waste bin and place them on the writing desk, please tell your team's country."}
      - {level: 3, styles: [casual_verb, contraction], text: "Grab the cookies outta the waste bin, stick 'em on the writing desk, and tell your team's country."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "say the day of the week, grasp the notebook from the writing desk, hand it to Victor in the writing desk, and answer a question."
    tasks: [[wait_for_user_instruction, [the_day_of_the_week]], [update_object_location, [notebook, writing_desk]], [get_object, [notebook, writing_desk]], [find_person_in_room, [victor, writing_desk]], [handover_object, [notebook]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please say the day of the week, then grasp the notebook from the writing desk and hand it to Victor, who is in the writing desk, and finally answer a question."}
      - {level: 3, styles: [casual_verb, split], text: "Say the day of the week first. Then grab the notebook from the writing desk, give it to Victor in the writing desk, and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for Jonas in the armchair, grasp the dish soap from the dresser, and place it on the counter."
    tasks: [[find_person_in_room, [jonas, armchair]], [update_object_location, [dish_soap, dresser]], [get_object, [dish_soap, dresser]], [put_object_in_location, [counter, dish_soap]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please look for Jonas in the armchair, then grasp the dish soap from the dresser and place it on the counter?"}
      - {level: 3, styles: [casual_verb], text: "Find Jonas in the armchair, then grab the dish soap off the dresser and pop it on the counter."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the mug from the display cabinet, give it to me, and navigate to the storage chest."
    tasks: [[update_object_location, [mug, display_cabinet]], [get_object, [mug, display_cabinet]], [save_position, [current_loc]], [deliver_in_position, [mug, current_loc]], [go_to_location, [storage_chest]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Kindly take the mug from the display cabinet and give it to me. Afterwards, please navigate to the storage chest."}
      - {level: 3, styles: [casual_verb, filler], text: "Bring me the mug from the display cabinet, then, uh, head to the storage chest."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the cookies from the writing desk, go to the writing desk, and hand it to Jonas."
    tasks: [[update_object_location, [cookies, writing_desk]], [get_object, [cookies, writing_desk]], [find_person_in_room, [jonas, writing_desk]], [handover_object, [cookies]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please grasp the cookies from the writing desk, go to the writing desk, and hand them to Jonas, who will be there."}
      - {level: 3, styles: [casual_verb, contraction], text: "Grab the cookies from the writing desk, go to the writing desk and give 'em to Jonas."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the breakfast table, tell what day is today, and say the day of the month."
    tasks: [[go_to_location, [breakfast_table]], [wait_for_user_instruction, [what_day_is_today]], [wait_for_user_instruction, [the_day_of_the_month]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please navigate to the breakfast table. Once there, tell what day is today and say the day of the month."}
      - {level: 3, styles: [casual_verb, question], text: "Can you head to the breakfast table, tell what day is today and say the day of the month?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "answer the question of the person raising their right arm in the kitchen"
    structure: answerToGestPrsInRoom
    tasks: [[find_person_in_room, [man, kitchen, raising_right_arm]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would kindly ask you to answer the question of the person in the kitchen who is raising their right arm."}
      - {level: 2, styles: [reorder, punctuation], text: "In the kitchen there is a person raising their right arm; answer the question they have."}
      - {level: 3, styles: [question], text: "Can you answer the question from the person raising their right arm in the kitchen?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "bring me a milk from the counter"
    structure: bringMeObjFromPlcmt
    tasks: [[update_object_location, [milk, counter]], [get_object, [milk, counter]], [save_position, [current_loc]], [deliver_in_position, [milk, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Would you be so kind as to bring me a milk, which you will find on the counter?"}
      - {level: 2, styles: [reorder], text: "From the counter, bring me a milk."}
      - {level: 3, styles: [casual_verb, question], text: "Grab me a milk off the counter, would you?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me how many people in the kitchen are wearing black jackets"
    structure: countClothPrsInRoom
    tasks: [[count_people, [kitchen, black, jacket]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me how many people in the kitchen are wearing black jackets?"}
      - {level: 2, styles: [reorder, relative, question, split], text: "In the kitchen, how many people are there who are wearing black jackets? Tell me."}
      - {level: 3, styles: [question, ellipsis, punctuation], text: "black jackets in the kitchen... how many people are wearing them?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me how many snacks there are on the pantry"
    structure: countObjOnPlcmt
    tasks: [[count_objects, [snacks, pantry]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would appreciate it if you could tell me how many snacks there are on the pantry."}
      - {level: 2, styles: [question, split, polite], text: "How many snacks are there on the pantry? Please let me know."}
      - {level: 3, styles: [ellipsis, question, punctuation], text: "Snacks on the pantry — how many?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me how many waving persons are in the living room"
    structure: countPrsInRoom
    tasks: [[count_people, [living_room, waving]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please tell me the number of persons in the living room who are waving."}
      - {level: 2, styles: [question, split, polite], text: "How many waving persons are in the living room? Tell me, please."}
      - {level: 3, styles: [filler, question], text: "So how many waving persons are there in the living room?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "follow victor from the pantry to the bedroom"
    structure: followNameFromBeacToRoom
    tasks: [[find_person_in_room, [victor, pantry]], [follow_person, [victor, bedroom]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to Victor at the pantry and follow him all the way to the bedroom."}
      - {level: 2, styles: [reorder, pronoun], text: "Victor will be at the pantry; follow him from there to the bedroom."}
      - {level: 3, styles: [casual_verb], text: "Tag along with Victor from the pantry to the bedroom."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "follow the person pointing to the right at the armchair"
    structure: followPrsAtLoc
    tasks: [[find_person_in_room, [man, armchair, pointing_right]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly follow the person at the armchair who is pointing to the right."}
      - {level: 2, styles: [reorder, split, contraction], text: "At the armchair there's a person pointing to the right. Follow them."}
      - {level: 3, styles: [casual_verb], text: "Go after the person pointing to the right at the armchair."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "lead the person wearing a blue coat from the pantry to the couch"
    structure: guideClothPrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, pantry, blue, coat]], [guide_person, [man, couch]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, question], text: "Would you please lead the person who is wearing a blue coat from the pantry to the couch?"}
      - {level: 2, styles: [reorder, punctuation], text: "There is a person wearing a blue coat at the pantry; lead them to the couch."}
      - {level: 3, styles: [casual_verb, described], text: "Take the person in the blue coat from the pantry over to the couch."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "guide omar from the counter to the storage chest"
    structure: guideNameFromBeacToBeac
    tasks: [[find_person_in_room, [omar, counter]], [guide_person, [omar, storage_chest]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please guide Omar from the counter to the storage chest, making sure he arrives safely."}
      - {level: 2, styles: [reorder, split, pronoun], text: "Omar is at the counter. Guide him to the storage chest."}
      - {level: 3, styles: [casual_verb], text: "walk omar from the counter over to the storage chest"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "escort the person raising their left arm from the armchair to the living room"
    structure: guidePrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, armchair, raising_left_arm]], [guide_person, [man, living_room]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "I would like you to escort the person who is raising their left arm from the armchair to the living room."}
      - {level: 2, styles: [reorder, punctuation], text: "From the armchair to the living room: escort the person raising their left arm."}
      - {level: 3, styles: [casual_verb], text: "Take the person raising their left arm from the armchair to the living room."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "meet nora at the bed then look for them in the study"
    structure: meetNameAtLocThenFindInRm
    tasks: [[meet_person, [nora, bed]], [find_person_in_room, [nora, study]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please meet Nora at the bed, and afterwards look for her in the study."}
      - {level: 2, styles: [split, pronoun], text: "Meet Nora at the bed. After that, find her in the study."}
      - {level: 3, styles: [casual_verb, pronoun], text: "Meet up with nora at the bed, then go search for her in the study."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell what day is tomorrow to the person raising their left arm in the bedroom"
    structure: talkInfoToGestPrsInRoom
    tasks: [[find_person_in_room, [man, bedroom, raising_left_arm]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please tell what day is tomorrow to the person in the bedroom who is raising their left arm."}
      - {level: 2, styles: [reorder], text: "Find the person raising their left arm in the bedroom and tell them what day is tomorrow."}
      - {level: 3, styles: [question, split, contraction, punctuation], text: "The person raising their left arm in the bedroom? Tell 'em what day is tomorrow."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me what is the lightest drink on the coffee table"
    structure: tellCatPropOnPlcmt
    tasks: [[tell_extreme_object, [lightest, coffee_table, drinks]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me what the lightest drink on the coffee table is?"}
      - {level: 2, styles: [reorder, question, split], text: "On the coffee table, which drink is the lightest? Tell me."}
      - {level: 3, styles: [question, contraction], text: "What's the lightest drink on the coffee table?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me what is the thinnest object on the display cabinet"
    structure: tellObjPropOnPlcmt
    tasks: [[tell_extreme_object, [thinnest, display_cabinet]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to tell me which is the thinnest object on the display cabinet."}
      - {level: 2, styles: [reorder], text: "Tell me which object on the display cabinet is the thinnest."}
      - {level: 3, styles: [question, contraction, filler], text: "Hey, what's the thinnest object on the display cabinet?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell the gesture of the person at the armchair to the person at the waste bin"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [[tell_person_info, [gesture, armchair, waste_bin]]]
    rewordings:
      - {level: 1, styles: [polite, relative, reorder], text: "Please tell the person who is at the waste bin the gesture of the person who is at the armchair."}
      - {level: 2, styles: [split], text: "Look at the person at the armchair and note the gesture. Then tell it to the person at the waste bin."}
      - {level: 3, styles: [question, split, casual_verb], text: "What gesture is the person at the armchair making? Go tell the person at the waste bin."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me the pose of the person in the kitchen"
    structure: tellPrsInfoInLoc
    tasks: [[tell_person_info, [pose, kitchen]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly tell me the pose of the person in the kitchen?"}
      - {level: 2, styles: [relative], text: "Tell me the pose of the person who is in the kitchen."}
      - {level: 3, styles: [question, contraction], text: "What's the pose of the person in the kitchen?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a notebook in the living room then get it and bring it to me"
    structure: findObjInRoom+takeObj+deliverObjToMe
    tasks: [[update_object_location, [notebook, living_room]], [get_object, [notebook, living_room]], [save_position, [current_loc]], [deliver_in_position, [notebook, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please look for a notebook in the living room, and once you have found it, get it and bring it to me."}
      - {level: 2, styles: [split], text: "Look for a notebook in the living room. Get it and bring it back to me."}
      - {level: 3, styles: [casual_verb], text: "Hunt down a notebook in the living room and bring it to me."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "locate a popcorn in the bedroom then grasp it and deliver it to elena in the living room"
    structure: findObjInRoom+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [popcorn, bedroom]], [get_object, [popcorn, bedroom]], [find_person_in_room, [elena, living_room]], [handover_object, [popcorn]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please locate a popcorn in the bedroom, grasp it, and deliver it to Elena, who is in the living room."}
      - {level: 2, styles: [reorder, split, pronoun], text: "Elena is in the living room. Locate a popcorn in the bedroom, grasp it and deliver it to her."}
      - {level: 3, styles: [casual_verb], text: "Grab a popcorn from the bedroom and take it to elena in the living room."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "locate a cleaning supply in the study then take it and deliver it to the person raising their right arm in the living room"
    structure: findObjInRoom+takeObj+deliverObjToPrsInRoom
    tasks: [[update_object_location, [cleaning_supplies, study]], [get_object, [cleaning_supplies, study]], [find_person_in_room, [man, living_room, raising_right_arm]], [handover_object, [cleaning_supplies]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, question], text: "Would you please locate a cleaning supply in the study, take it, and deliver it to the person in the living room who is raising their right arm?"}
      - {level: 2, styles: [split], text: "Locate a cleaning supply in the study and take it. Then deliver it to the person raising their right arm in the living room."}
      - {level: 3, styles: [casual_verb], text: "Grab a cleaning supply from the study and hand it to the person raising their right arm in the living room."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a sparkling water in the kitchen then grasp it and put it on the coffee table"
    structure: findObjInRoom+takeObj+placeObjOnPlcmt
    tasks: [[update_object_location, [sparkling_water, kitchen]], [get_object, [sparkling_water, kitchen]], [put_object_in_location, [coffee_table, sparkling_water]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly find a sparkling water in the kitchen, grasp it, and then put it on the coffee table."}
      - {level: 2, styles: [reorder], text: "In the kitchen, find a sparkling water, then grasp it and put it on the coffee table."}
      - {level: 3, styles: [casual_verb], text: "Grab a sparkling water from the kitchen and set it down on the coffee table."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a cereal bowl in the bedroom then take it and throw it in the trash"
    structure: findObjInRoom+takeObj+putObjInTrash
    tasks: [[update_object_location, [cereal_bowl, bedroom]], [get_object, [cereal_bowl, bedroom]], [put_object_in_location, [waste_bin, cereal_bowl]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please find a cereal bowl that is in the bedroom, then take it and throw it in the trash."}
      - {level: 2, styles: [split], text: "Find a cereal bowl in the bedroom. Take it and throw it in the trash."}
      - {level: 3, styles: [casual_verb, contraction, punctuation], text: "There's a cereal bowl in the bedroom — grab it and toss it in the trash."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a waving person in the bedroom and answer a question"
    structure: findPrsInRoom+answerQuestion
    tasks: [[find_person_in_room, [man, bedroom, waving]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please look for a person who is waving in the bedroom and answer a question."}
      - {level: 2, styles: [reorder], text: "In the bedroom, look for a waving person, then answer a question."}
      - {level: 3, styles: [question, casual_verb], text: "Can you find the waving person in the bedroom and answer a question?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a waving person in the hallway and follow them to the study"
    structure: findPrsInRoom+followPrsToRoom
    tasks: [[find_person_in_room, [man, hallway, waving]], [follow_person, [man, study]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please look for a person who is waving in the hallway and follow them to the study."}
      - {level: 2, styles: [question, polite], text: "Could you look for a waving person in the hallway and then follow them to the study?"}
      - {level: 3, styles: [casual_verb], text: "Find the waving person in the hallway and tail them to the study."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a lying person in the living room and take them to the refrigerator"
    structure: findPrsInRoom+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, living_room, lying]], [guide_person, [man, refrigerator]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, question], text: "Would you please look for a person who is lying in the living room and take them to the refrigerator?"}
      - {level: 2, styles: [reorder], text: "In the living room, look for a lying person and take them to the refrigerator."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, find the lying person in the living room and walk them over to the refrigerator."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a person pointing to the left in the kitchen and say your teams affiliation"
    structure: findPrsInRoom+talkInfo
    tasks: [[find_person_in_room, [man, kitchen, pointing_left]], [wait_for_user_instruction, [your_teams_affiliation]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please look for a person who is pointing to the left in the kitchen and say your teams affiliation."}
      - {level: 2, styles: [split], text: "Look for a person pointing to the left in the kitchen. Then say your teams affiliation."}
      - {level: 3, styles: [casual_verb], text: "Find the person pointing to the left in the kitchen and tell them your teams affiliation."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the bed then find a popcorn and fetch it and bring it to me"
    structure: goToLoc+findObj+takeObj+deliverObjToMe
    tasks: [[update_object_location, [popcorn, bed]], [get_object, [popcorn, bed]], [save_position, [current_loc]], [deliver_in_position, [popcorn, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the bed, find a popcorn there, fetch it, and bring it to me."}
      - {level: 2, styles: [split], text: "Navigate to the bed and find a popcorn. Fetch it and bring it to me."}
      - {level: 3, styles: [casual_verb], text: "Head to the bed, grab a popcorn and bring it back to me."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the study then look for a granola bar and take it and give it to mia in the hallway"
    structure: goToLoc+findObj+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [granola_bar, study]], [get_object, [granola_bar, study]], [find_person_in_room, [mia, hallway]], [handover_object, [granola_bar]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "Please go to the study and look for a granola bar; then take it and give it to Mia, who is in the hallway."}
      - {level: 2, styles: [reorder, split, pronoun], text: "Mia is in the hallway. Go to the study, look for a granola bar, take it and give it to her."}
      - {level: 3, styles: [casual_verb], text: "Head to the study, grab a granola bar and hand it to mia in the hallway."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the side table then locate a cookies and take it and bring it to the lying person in the kitchen"
    structure: goToLoc+findObj+takeObj+deliverObjToPrsInRoom
    tasks: [[update_object_location, [cookies, side_table]], [get_object, [cookies, side_table]], [find_person_in_room, [man, kitchen, lying]], [handover_object, [cookies]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please navigate to the side table, locate a cookies, take it, and bring it to the person who is lying in the kitchen."}
      - {level: 2, styles: [split], text: "Navigate to the side table and locate a cookies there. Take it and bring it to the lying person in the kitchen."}
      - {level: 3, styles: [casual_verb], text: "Go over to the side table, grab a cookies and take it to the lying person in the kitchen."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the pantry then locate a scrub brush and get it and put it on the counter"
    structure: goToLoc+findObj+takeObj+placeObjOnPlcmt
    tasks: [[update_object_location, [scrub_brush, pantry]], [get_object, [scrub_brush, pantry]], [put_object_in_location, [counter, scrub_brush]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you navigate to the pantry, locate a scrub brush, get it, and put it on the counter?"}
      - {level: 2, styles: [reorder, ellipsis, punctuation], text: "At the pantry, locate a scrub brush; get it and put it on the counter."}
      - {level: 3, styles: [casual_verb], text: "Head to the pantry, grab a scrub brush and stick it on the counter."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the hallway then locate a notebook and grasp it and throw it in the trash"
    structure: goToLoc+findObj+takeObj+putObjInTrash
    tasks: [[update_object_location, [notebook, hallway]], [get_object, [notebook, hallway]], [put_object_in_location, [waste_bin, notebook]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the hallway, locate a notebook that is there, grasp it, and throw it in the trash."}
      - {level: 2, styles: [split], text: "Navigate to the hallway and locate a notebook. Grasp it and then throw it in the trash."}
      - {level: 3, styles: [casual_verb, filler], text: "Um, go to the hallway, grab a notebook and chuck it in the trash."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the counter then look for the person pointing to the right and follow them"
    structure: goToLoc+findPrs+followPrs
    tasks: [[find_person_in_room, [man, counter, pointing_right]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please navigate to the counter, look for the person who is pointing to the right, and follow them."}
      - {level: 2, styles: [split], text: "Navigate to the counter. Look for the person pointing to the right there and follow them."}
      - {level: 3, styles: [casual_verb], text: "Head to the counter, find the person pointing to the right and go after them."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the coffee table then find the person raising their right arm and say what day is today"
    structure: goToLoc+findPrs+talkInfo
    tasks: [[find_person_in_room, [man, coffee_table, raising_right_arm]], [wait_for_user_instruction, [what_day_is_today]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly navigate to the coffee table, find the person who is raising their right arm, and say what day is today."}
      - {level: 2, styles: [split], text: "Navigate to the coffee table and find the person raising their right arm. Then say what day is today."}
      - {level: 3, styles: [casual_verb], text: "Go over to the coffee table, find the person raising their right arm and tell them what day is today."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the refrigerator then meet jonas and escort them to the bedroom"
    structure: goToLoc+meetName+guidePrsToBeacon
    tasks: [[meet_person, [jonas, refrigerator]], [guide_person, [jonas, bedroom]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to the refrigerator, meet Jonas there, and escort him to the bedroom."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "Jonas will be at the refrigerator; go there, meet him and escort him to the bedroom."}
      - {level: 3, styles: [casual_verb, pronoun], text: "Head to the refrigerator, meet jonas and walk him to the bedroom."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the waste bin then meet omar and answer a quiz"
    structure: goToLoc+meetName+answerQuestion
    tasks: [[meet_person, [omar, waste_bin]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go to the waste bin, meet Omar, and then answer a quiz."}
      - {level: 2, styles: [split], text: "Go to the waste bin and meet Omar. After that, answer a quiz."}
      - {level: 3, styles: [casual_verb, filler], text: "Swing by the waste bin, meet omar, and answer a quiz, ok?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "say hello to the person wearing a black shirt in the hallway and follow them to the couch"
    structure: greetClothDscInRm+followPrsToRoom
    tasks: [[find_person_in_room, [man, hallway, black, shirt]], [greet_person, [man]], [follow_person, [man, couch]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please say hello to the person in the hallway who is wearing a black shirt, and then follow them to the couch."}
      - {level: 2, styles: [reorder], text: "In the hallway, say hello to the person wearing a black shirt and follow them to the couch."}
      - {level: 3, styles: [casual_verb, described], text: "Say hi to the person in the black shirt in the hallway, then follow them to the couch."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "introduce yourself to the person wearing a white t shirt in the kitchen and tell the time"
    structure: greetClothDscInRm+talkInfo
    tasks: [[find_person_in_room, [man, kitchen, white, t_shirt]], [greet_person, [man]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described, question], text: "Would you please introduce yourself to the person who is wearing a white t shirt in the kitchen and tell the time?"}
      - {level: 2, styles: [split], text: "Introduce yourself to the person wearing a white t shirt in the kitchen. Then tell the time."}
      - {level: 3, styles: [described], text: "Introduce yourself to the person in the white t shirt in the kitchen and tell them the time."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "salute nora in the living room and escort them to the nightstand"
    structure: greetNameInRm+guidePrsToBeacon
    tasks: [[find_person_in_room, [nora, living_room]], [greet_person, [nora]], [guide_person, [nora, nightstand]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please salute Nora in the living room and then escort her to the nightstand."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "Nora is in the living room; salute her and escort her to the nightstand."}
      - {level: 3, styles: [casual_verb, pronoun], text: "Say hi to nora in the living room and walk her to the nightstand."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "meet jonas in the bedroom and say your teams name"
    structure: meetPrsAtBeac+talkInfo
    tasks: [[meet_person, [jonas, bedroom]], [wait_for_user_instruction, [your_teams_name]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please meet Jonas in the bedroom and say your teams name?"}
      - {level: 2, styles: [reorder, pronoun], text: "In the bedroom, meet Jonas and say your teams name to him."}
      - {level: 3, styles: [casual_verb, pronoun], text: "Meet up with jonas in the bedroom, tell him your teams name."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "take an apple juice from the side table and deliver it to felix in the bedroom"
    structure: takeObjFromPlcmt+deliverObjToNameAtBeac
    tasks: [[update_object_location, [apple_juice, side_table]], [get_object, [apple_juice, side_table]], [find_person_in_room, [felix, bedroom]], [handover_object, [apple_juice]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take an apple juice from the side table and deliver it to Felix, who is in the bedroom."}
      - {level: 2, styles: [reorder, split, pronoun], text: "Felix is in the bedroom. Take an apple juice from the side table and deliver it to him."}
      - {level: 3, styles: [casual_verb], text: "Grab an apple juice off the side table and bring it to felix in the bedroom."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp an apple juice from the bookshelf and put it on the dresser"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [[update_object_location, [apple_juice, bookshelf]], [get_object, [apple_juice, bookshelf]], [put_object_in_location, [dresser, apple_juice]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly grasp an apple juice from the bookshelf and put it on the dresser?"}
      - {level: 2, styles: [reorder], text: "From the bookshelf, grasp an apple juice and put it on the dresser."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Take an apple juice off the bookshelf and onto the dresser."}
