# Held-out set: hand-written rewordings of generated commands (the thesis grammar, 2016
# Category I, the 2024-2026 set) in an arena the development set does not use, with the task
# list of the command each rewords. Levels follow the 2026 rule: 1 the most formal or
# complex, 3 the simplest and most natural.
#
# The originals come from the project's command generator run on the Lakeside test arena
# (thesis grammar seed 21, 2016 Category I seed 22, 2024-2026 set seed 23); each original's
# text and task list are copied unchanged. The rewordings keep every object, category,
# placement, room, person name, gesture, pose, clothing and thing to say in the original's
# words; only verbs, function words and sentence shape change, so the same tasks in the same
# order stay the right answer. This set is for measuring how the interpreter generalises:
# do not tune the interpreter to it.
items:
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the scullery and tell the day of the week"
    tasks: [["find_person_in_room", ["man_call", "scullery"]], ["wait_for_user_instruction", ["the_day_of_the_week"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please look for the person who is calling in the scullery and tell them the day of the week."}
      - {level: 3, styles: [ellipsis, punctuation, contraction], text: "the calling person in the scullery -- tell 'em the day of the week"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the workshop and look for the tape measure"
    tasks: [["update_object_location", ["tape_measure", "workshop"]], ["get_object", ["tape_measure", "workshop"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Would you kindly navigate to the workshop and look for the tape measure?"}
      - {level: 3, styles: [casual_verb], text: "head to the workshop and search for the tape measure"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the tape measure from the tool chest and deliver it to me"
    tasks: [["update_object_location", ["tape_measure", "tool_chest"]], ["get_object", ["tape_measure", "tool_chest"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["tape_measure", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, relative], text: "I'd like you to get the tape measure that is on the tool chest and deliver it to me."}
      - {level: 3, styles: [casual_verb], text: "grab me the tape measure off the tool chest"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the tape measure from the chopping block and take it to Ingrid at the workshop"
    tasks: [["update_object_location", ["tape_measure", "chopping_block"]], ["get_object", ["tape_measure", "chopping_block"]], ["find_person_in_room", ["ingrid", "workshop"]], ["handover_object", ["tape_measure"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the tape measure from the chopping block and bring it to Ingrid, who is at the workshop."}
      - {level: 3, styles: [reorder, casual_verb], text: "from the chopping block, grab the tape measure and drop it off with Ingrid at the workshop"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a person in the workshop and speak the date"
    tasks: [["find_person_in_room", ["workshop"]], ["wait_for_user_instruction", ["the_date"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Could you please find a person in the workshop and tell them the date?"}
      - {level: 3, styles: [filler, punctuation], text: "Okay so... find a person in the workshop, tell them the date."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "reach the nursery and look for the scrub brush"
    tasks: [["update_object_location", ["scrub_brush", "nursery"]], ["get_object", ["scrub_brush", "nursery"]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb], text: "I would like you to reach the nursery and then search for the scrub brush."}
      - {level: 3, styles: [ellipsis, punctuation], text: "nursery -- find the scrub brush"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find the calling person in the workshop and follow her"
    tasks: [["update_object_location", ["man_call", "workshop"]], ["get_object", ["man_call"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Would you please find the person who is calling in the workshop and follow her?"}
      - {level: 3, styles: [casual_verb], text: "find the calling person in the workshop and go after her"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the workshop, look for a person and follow her to the gallery"
    tasks: [["update_object_location", ["man", "workshop"]], ["get_object", ["man", "gallery"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the workshop, look for a person there, and follow her to the gallery."}
      - {level: 3, styles: [split], text: "Go to the workshop. Find a person and follow her to the gallery."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the scrub brush from the chopping block and carry it to Ingrid which is in the sun lounge"
    tasks: [["update_object_location", ["scrub_brush", "chopping_block"]], ["get_object", ["scrub_brush", "chopping_block"]], ["find_person_in_room", ["ingrid", "sun_lounge"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, casual_verb], text: "Could you pick up the scrub brush from the chopping block and carry it to Ingrid, who is in the sun lounge?"}
      - {level: 3, styles: [reorder, contraction, casual_verb, pronoun], text: "Ingrid's in the sun lounge -- grab the scrub brush from the chopping block and bring it to her"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get into the workshop, find a person and say the name of your team"
    tasks: [["find_person_in_room", ["workshop"]], ["wait_for_user_instruction", ["the_name_of_your_team"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please enter the workshop, find a person, and say the name of your team to them."}
      - {level: 3, styles: [reorder], text: "in the workshop, find a person and say the name of your team"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "reach the sun lounge, look for a person and follow her to the laundry"
    tasks: [["update_object_location", ["man", "sun_lounge"]], ["get_object", ["man", "laundry"]]]
    rewordings:
      - {level: 1, styles: [polite, split, pronoun], text: "Please go to the sun lounge and look for a person. When you find her, follow her to the laundry."}
      - {level: 3, styles: [casual_verb], text: "head to the sun lounge, find a person and tail her to the laundry"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a person in the workshop and answer a question"
    tasks: [["find_person_in_room", ["workshop"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Would you mind looking for a person in the workshop and answering a question they have?"}
      - {level: 3, styles: [split, contraction], text: "There's a person in the workshop. Answer a question for them."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the gallery and find the building blocks"
    tasks: [["update_object_location", ["building_blocks", "gallery"]], ["get_object", ["building_blocks", "gallery"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the gallery and locate the building blocks there."}
      - {level: 3, styles: [casual_verb], text: "go find the building blocks in the gallery"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a person in the scullery and tell the name of your team"
    tasks: [["find_person_in_room", ["scullery"]], ["wait_for_user_instruction", ["the_name_of_your_team"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, relative], text: "I'd like you to look for a person who is in the scullery and tell them the name of your team."}
      - {level: 3, styles: [contraction], text: "find a person in the scullery and tell 'em the name of your team"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the scullery and follow her to the nursery"
    tasks: [["update_object_location", ["man_call", "scullery"]], ["get_object", ["man_call", "nursery"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly look for the person who is calling in the scullery and follow her to the nursery."}
      - {level: 3, styles: [casual_verb], text: "find the calling person in the scullery and tag along with her to the nursery"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a person in the scullery and tell your name"
    tasks: [["find_person_in_room", ["scullery"]], ["wait_for_user_instruction", ["your_name"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please find a person in the scullery and tell them your name."}
      - {level: 3, styles: [filler], text: "um, find a person in the scullery and tell them your name"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "reach the workshop, find a person and speak what time is it"
    tasks: [["find_person_in_room", ["workshop"]], ["wait_for_user_instruction", ["what_time_is_it"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please make your way to the workshop, find a person, and tell them what time is it."}
      - {level: 3, styles: [casual_verb], text: "head over to the workshop, find a person, tell them what time is it"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get into the laundry, look for a person and answer a question"
    tasks: [["find_person_in_room", ["laundry"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Would you please enter the laundry, look for a person, and answer a question from them?"}
      - {level: 3, styles: [reorder], text: "in the laundry, find a person and answer a question"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the banana from the console table and carry it to Mary Ann at the nursery"
    tasks: [["update_object_location", ["banana", "console_table"]], ["get_object", ["banana", "console_table"]], ["find_person_in_room", ["mary_ann", "nursery"]], ["handover_object", ["banana"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please get the banana that is on the console table and carry it to Mary Ann, who is at the nursery."}
      - {level: 3, styles: [casual_verb], text: "grab the banana off the console table and hand it to Mary Ann in the nursery"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the nursery and answer a question"
    tasks: [["find_person_in_room", ["man_call", "nursery"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Could you look for the person who is calling in the nursery and answer a question for them?"}
      - {level: 3, styles: [split], text: "The calling person in the nursery has a question. Answer it."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the scrub brush from the recycling bin and carry it to Kenji which is in the sun lounge"
    tasks: [["update_object_location", ["scrub_brush", "recycling_bin"]], ["get_object", ["scrub_brush", "recycling_bin"]], ["find_person_in_room", ["kenji", "sun_lounge"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to get the scrub brush from the recycling bin and carry it to Kenji, who is in the sun lounge."}
      - {level: 3, styles: [reorder, contraction, pronoun, casual_verb], text: "Kenji's in the sun lounge, take him the scrub brush from the recycling bin"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the tape measure from the pantry shelf and take it to the breakfast bar"
    tasks: [["update_object_location", ["tape_measure", "pantry_shelf"]], ["get_object", ["tape_measure", "pantry_shelf"]], ["put_object_in_location", ["breakfast_bar", "tape_measure"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please get the tape measure from the pantry shelf and bring it over to the breakfast bar."}
      - {level: 3, styles: [casual_verb], text: "move the tape measure from the pantry shelf to the breakfast bar"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the banana from the counter and carry it to me"
    tasks: [["update_object_location", ["banana", "counter"]], ["get_object", ["banana", "counter"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["banana", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Would you mind taking the banana from the counter and carrying it to me?"}
      - {level: 3, styles: [ellipsis, punctuation, polite], text: "banana from the counter -- bring it here, please!"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the banana from the pantry shelf and carry it to the chopping block"
    tasks: [["update_object_location", ["banana", "pantry_shelf"]], ["get_object", ["banana", "pantry_shelf"]], ["put_object_in_location", ["chopping_block", "banana"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, casual_verb], text: "Please pick up the banana that is on the pantry shelf and carry it to the chopping block."}
      - {level: 3, styles: [reorder, casual_verb], text: "from the pantry shelf, take the banana over to the chopping block"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the sun lounge, find a person and tell the day of the month"
    tasks: [["find_person_in_room", ["sun_lounge"]], ["wait_for_user_instruction", ["the_day_of_the_month"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Could you navigate to the sun lounge, find a person there, and tell them the day of the month?"}
      - {level: 3, styles: [casual_verb, contraction], text: "head to the sun lounge, find a person, tell 'em the day of the month"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find the calling person in the gallery and tell the date"
    tasks: [["find_person_in_room", ["man_call", "gallery"]], ["wait_for_user_instruction", ["the_date"]]]
    rewordings:
      - {level: 1, styles: [reorder, relative, polite, described], text: "In the gallery there is a person who is calling; kindly find them and tell them the date."}
      - {level: 3, styles: [ellipsis, punctuation], text: "calling person in the gallery? tell them the date"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the nursery, find a person and say what day is today"
    tasks: [["find_person_in_room", ["nursery"]], ["wait_for_user_instruction", ["what_day_is_today"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction], text: "I'd like you to navigate to the nursery, find a person, and say what day is today."}
      - {level: 3, styles: [split], text: "Go to the nursery. Find a person and tell them what day is today."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the building blocks from the chopping block and bring it to Pedro at the workshop"
    tasks: [["update_object_location", ["building_blocks", "chopping_block"]], ["get_object", ["building_blocks", "chopping_block"]], ["find_person_in_room", ["pedro", "workshop"]], ["handover_object", ["building_blocks"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please grasp the building blocks that are on the chopping block and bring them to Pedro, who is at the workshop."}
      - {level: 3, styles: [casual_verb], text: "grab the building blocks off the chopping block and bring them to Pedro at the workshop"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the tape measure from the window sill and carry it to Oliver in the scullery"
    tasks: [["update_object_location", ["tape_measure", "window_sill"]], ["get_object", ["tape_measure", "window_sill"]], ["find_person_in_room", ["oliver", "scullery"]], ["handover_object", ["tape_measure"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Would you kindly take the tape measure from the window sill and carry it to Oliver in the scullery?"}
      - {level: 3, styles: [reorder, casual_verb, pronoun], text: "Oliver in the scullery needs the tape measure from the window sill, bring it to him"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the scullery and tell what day is tomorrow"
    tasks: [["find_person_in_room", ["man_call", "scullery"]], ["wait_for_user_instruction", ["what_day_is_tomorrow"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Would you mind looking for the person who is calling in the scullery and telling them what day is tomorrow?"}
      - {level: 3, styles: [split, contraction], text: "There's a calling person in the scullery. Tell them what day is tomorrow."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the laundry and speak what time is it"
    tasks: [["find_person_in_room", ["man_call", "laundry"]], ["wait_for_user_instruction", ["what_time_is_it"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please look for the calling person in the laundry and tell them what time is it."}
      - {level: 3, styles: [described, contraction, relative], text: "find the person who's calling in the laundry and tell them what time is it"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the scrub brush from the tool chest and take it to Zoe in the gallery"
    tasks: [["update_object_location", ["scrub_brush", "tool_chest"]], ["get_object", ["scrub_brush", "tool_chest"]], ["find_person_in_room", ["zoe", "gallery"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to get the scrub brush from the tool chest and take it to Zoe, who is in the gallery."}
      - {level: 3, styles: [casual_verb], text: "grab the scrub brush from the tool chest, drop it off with Zoe in the gallery"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the building blocks from the piano and carry it to the coffee table"
    tasks: [["update_object_location", ["building_blocks", "piano"]], ["get_object", ["building_blocks", "piano"]], ["put_object_in_location", ["coffee_table", "building_blocks"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Could you get the building blocks from the piano and carry them to the coffee table?"}
      - {level: 3, styles: [casual_verb], text: "move the building blocks from the piano over to the coffee table"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find the calling person in the sun lounge and say your name"
    tasks: [["find_person_in_room", ["man_call", "sun_lounge"]], ["wait_for_user_instruction", ["your_name"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please find the person who is calling in the sun lounge and say your name to them."}
      - {level: 3, styles: [ellipsis, punctuation], text: "Calling person, sun lounge: say your name!"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a person in the gallery and follow her to the sun lounge"
    tasks: [["update_object_location", ["man", "gallery"]], ["get_object", ["man", "sun_lounge"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly look for a person in the gallery and follow her to the sun lounge."}
      - {level: 3, styles: [ellipsis, punctuation], text: "gallery: find a person, follow her to the sun lounge"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the teddy bear from the spice rack, deliver it to me, and navigate to the recycling bin."
    tasks: [["update_object_location", ["teddy_bear", "spice_rack"]], ["get_object", ["teddy_bear", "spice_rack"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["teddy_bear", "current_loc"]], ["go_to_location", ["recycling_bin"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please get the teddy bear from the spice rack, deliver it to me, and afterwards navigate to the recycling bin."}
      - {level: 3, styles: [casual_verb], text: "grab me the teddy bear off the spice rack, then head to the recycling bin"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say what day is tomorrow, get the teddy bear from the counter, and go to the fruit bowl stand."
    tasks: [["wait_for_user_instruction", ["what_day_is_tomorrow"]], ["update_object_location", ["teddy_bear", "counter"]], ["get_object", ["teddy_bear", "counter"]], ["go_to_location", ["fruit_bowl_stand"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "First, could you say what day is tomorrow? Then please get the teddy bear from the counter and go to the fruit bowl stand."}
      - {level: 3, styles: [casual_verb], text: "say what day is tomorrow, grab the teddy bear from the counter, then go to the fruit bowl stand"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate Grace in the piano, answer a question, and navigate to the fruit bowl stand."
    tasks: [["find_person_in_room", ["grace", "piano"]], ["wait_for_user_instruction", ["a_question"]], ["go_to_location", ["fruit_bowl_stand"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Would you please locate Grace at the piano, answer a question she has, and then navigate to the fruit bowl stand?"}
      - {level: 3, styles: [split, contraction, pronoun], text: "Grace's at the piano. Find her, answer a question, then go to the fruit bowl stand."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell your team's name, tell the time, and say the time."
    tasks: [["wait_for_user_instruction", ["your_teams_name"]], ["wait_for_user_instruction", ["the_time"]], ["wait_for_user_instruction", ["the_time"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell your team's name, then tell the time, and finally say the time once more."}
      - {level: 3, styles: [ellipsis], text: "tell your team's name and the time, then say the time again"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the recycling bin, pick up the orange juice, and place it on the tool chest."
    tasks: [["update_object_location", ["orange_juice", "recycling_bin"]], ["get_object", ["orange_juice", "recycling_bin"]], ["put_object_in_location", ["tool_chest", "orange_juice"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, relative], text: "I'd like you to go to the recycling bin, pick up the orange juice that is there, and place it on the tool chest."}
      - {level: 3, styles: [casual_verb], text: "head to the recycling bin, grab the orange juice and put it on the tool chest"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the rubber duck from the counter, navigate to the chopping block, and hand it to Lucia."
    tasks: [["update_object_location", ["rubber_duck", "counter"]], ["get_object", ["rubber_duck", "counter"]], ["find_person_in_room", ["lucia", "chopping_block"]], ["handover_object", ["rubber_duck"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Could you grasp the rubber duck from the counter, navigate to the chopping block, and hand it to Lucia there?"}
      - {level: 3, styles: [reorder, contraction, casual_verb, pronoun, punctuation], text: "Lucia's at the chopping block -- grab the rubber duck from the counter and take it to her"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "pick up the saucer from the coffee table, bring it to me, and pick up the saucer from the breakfast bar."
    tasks: [["update_object_location", ["saucer", "coffee_table"]], ["get_object", ["saucer", "coffee_table"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["saucer", "current_loc"]], ["update_object_location", ["saucer", "breakfast_bar"]], ["get_object", ["saucer", "breakfast_bar"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please pick up the saucer from the coffee table and bring it to me; after that, pick up the saucer from the breakfast bar as well."}
      - {level: 3, styles: [casual_verb], text: "bring me the saucer from the coffee table, then grab the saucer off the breakfast bar too"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the window sill, find Tobias in the console table, and answer a question."
    tasks: [["go_to_location", ["window_sill"]], ["find_person_in_room", ["tobias", "console_table"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please navigate to the window sill, then find Tobias, who is at the console table, and answer a question for him."}
      - {level: 3, styles: [casual_verb], text: "head to the window sill, then find Tobias at the console table and answer a question"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the chopping block, locate Mary Ann, and answer a question."
    tasks: [["find_person_in_room", ["mary_ann", "chopping_block"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Would you mind going to the chopping block, locating Mary Ann, and answering a question she asks you?"}
      - {level: 3, styles: [reorder], text: "at the chopping block, find Mary Ann and answer a question"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the lemonade from the window sill, take the kiwi from the piano, give it to Kenji in the wash basin, and answer a question."
    tasks: [["update_object_location", ["lemonade", "window_sill"]], ["get_object", ["lemonade", "window_sill"]], ["update_object_location", ["kiwi", "piano"]], ["get_object", ["kiwi", "piano"]], ["find_person_in_room", ["kenji", "wash_basin"]], ["handover_object", ["kiwi"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "Please take the lemonade from the window sill and the kiwi from the piano; give the kiwi to Kenji at the wash basin, and then answer a question."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "grab the lemonade from the window sill, then the kiwi from the piano, hand the kiwi to Kenji at the wash basin and answer a question"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say a joke, go to the wash basin, and grasp the mineral water from the tool chest."
    tasks: [["wait_for_user_instruction", ["a_joke"]], ["go_to_location", ["wash_basin"]], ["update_object_location", ["mineral_water", "tool_chest"]], ["get_object", ["mineral_water", "tool_chest"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Could you begin by saying a joke, then go to the wash basin, and finally grasp the mineral water from the tool chest?"}
      - {level: 3, styles: [split, casual_verb], text: "Tell a joke. Then head to the wash basin and grab the mineral water from the tool chest."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the detergent from the chopping block, deliver it to me, and look for Hugo in the crib."
    tasks: [["update_object_location", ["detergent", "chopping_block"]], ["get_object", ["detergent", "chopping_block"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["detergent", "current_loc"]], ["find_person_in_room", ["hugo", "crib"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to get the detergent from the chopping block and deliver it to me, and after that look for Hugo in the crib."}
      - {level: 3, styles: [casual_verb], text: "bring me the detergent off the chopping block, then search for Hugo in the crib"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the hammer from the breakfast bar, give it to Oliver in the chopping block, and get the saucer from the counter."
    tasks: [["update_object_location", ["hammer", "breakfast_bar"]], ["get_object", ["hammer", "breakfast_bar"]], ["find_person_in_room", ["oliver", "chopping_block"]], ["handover_object", ["hammer"]], ["update_object_location", ["saucer", "counter"]], ["get_object", ["saucer", "counter"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the hammer from the breakfast bar and give it to Oliver, who is at the chopping block; then get the saucer from the counter."}
      - {level: 3, styles: [reorder, casual_verb], text: "hand Oliver at the chopping block the hammer from the breakfast bar, then grab the saucer from the counter"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say your team's name, take the detergent from the recycling bin, give it to Mary Ann in the chopping block, and answer a question."
    tasks: [["wait_for_user_instruction", ["your_teams_name"]], ["update_object_location", ["detergent", "recycling_bin"]], ["get_object", ["detergent", "recycling_bin"]], ["find_person_in_room", ["mary_ann", "chopping_block"]], ["handover_object", ["detergent"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, split, relative, pronoun], text: "First please say your team's name. Then take the detergent from the recycling bin, give it to Mary Ann, who is at the chopping block, and answer a question she has."}
      - {level: 3, styles: [casual_verb], text: "say your team's name, grab the detergent from the recycling bin, hand it to Mary Ann at the chopping block, and answer a question"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find Pedro in the piano, locate Zoe in the chopping block, and navigate to the wash basin."
    tasks: [["find_person_in_room", ["pedro", "piano"]], ["find_person_in_room", ["zoe", "chopping_block"]], ["go_to_location", ["wash_basin"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please find Pedro at the piano, then locate Zoe at the chopping block, and finally navigate to the wash basin."}
      - {level: 3, styles: [ellipsis], text: "find Pedro at the piano, then Zoe at the chopping block, then go to the wash basin"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the rubber duck from the piano, deliver it on the spice rack, and find Ingrid in the breakfast bar."
    tasks: [["update_object_location", ["rubber_duck", "piano"]], ["get_object", ["rubber_duck", "piano"]], ["put_object_in_location", ["spice_rack", "rubber_duck"]], ["find_person_in_room", ["ingrid", "breakfast_bar"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Would you take the rubber duck from the piano, deliver it onto the spice rack, and then find Ingrid at the breakfast bar?"}
      - {level: 3, styles: [casual_verb], text: "move the rubber duck from the piano to the spice rack, then look for Ingrid at the breakfast bar"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate Hugo in the crib, answer a question, and tell your team's affiliation."
    tasks: [["find_person_in_room", ["hugo", "crib"]], ["wait_for_user_instruction", ["a_question"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please locate Hugo at the crib, answer a question he asks, and then tell your team's affiliation."}
      - {level: 3, styles: [contraction, split, pronoun], text: "Hugo's at the crib. Find him, answer a question and tell your team's affiliation."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for Mary Ann in the coffee table, answer a question, and say something about yourself."
    tasks: [["find_person_in_room", ["mary_ann", "coffee_table"]], ["wait_for_user_instruction", ["a_question"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Could you look for Mary Ann, who is at the coffee table, answer a question, and then say something about yourself?"}
      - {level: 3, styles: [filler], text: "um, find Mary Ann at the coffee table, answer a question, and say something about yourself"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the piano, get the kiwi from the recycling bin, and place it on the spice rack."
    tasks: [["go_to_location", ["piano"]], ["update_object_location", ["kiwi", "recycling_bin"]], ["get_object", ["kiwi", "recycling_bin"]], ["put_object_in_location", ["spice_rack", "kiwi"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go to the piano first; after that, get the kiwi from the recycling bin and place it on the spice rack."}
      - {level: 3, styles: [split, casual_verb], text: "Go to the piano. Then grab the kiwi off the recycling bin and pop it on the spice rack."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the orange juice from the workbench, say your team's country, and go to the console table."
    tasks: [["update_object_location", ["orange_juice", "workbench"]], ["get_object", ["orange_juice", "workbench"]], ["wait_for_user_instruction", ["your_teams_country"]], ["go_to_location", ["console_table"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction], text: "I'd like you to take the orange juice from the workbench, say your team's country, and then go to the console table."}
      - {level: 3, styles: [casual_verb, punctuation], text: "grab the orange juice from the workbench... say your team's country... then go to the console table"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the mango from the piano, pick up the hammer from the coffee table, and grasp the mango from the window sill."
    tasks: [["update_object_location", ["mango", "piano"]], ["get_object", ["mango", "piano"]], ["update_object_location", ["hammer", "coffee_table"]], ["get_object", ["hammer", "coffee_table"]], ["update_object_location", ["mango", "window_sill"]], ["get_object", ["mango", "window_sill"]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis], text: "Kindly collect the mango from the piano, followed by the hammer from the coffee table, and finally the mango from the window sill."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "grab the mango off the piano, the hammer off the coffee table, and the mango off the window sill"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell what day is tomorrow, locate Lucia in the breakfast bar, and say a joke."
    tasks: [["wait_for_user_instruction", ["what_day_is_tomorrow"]], ["find_person_in_room", ["lucia", "breakfast_bar"]], ["wait_for_user_instruction", ["a_joke"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Would you tell what day is tomorrow, then locate Lucia at the breakfast bar and say a joke to her?"}
      - {level: 3, styles: [split], text: "Say what day is tomorrow. Then find Lucia at the breakfast bar and tell a joke."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the spice rack, go to the tool chest, and navigate to the coffee table."
    tasks: [["go_to_location", ["spice_rack"]], ["go_to_location", ["tool_chest"]], ["go_to_location", ["coffee_table"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the spice rack, then proceed to the tool chest, and finally navigate to the coffee table."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "head to the spice rack, then the tool chest, then the coffee table"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find Tobias in the crib, take the screwdriver from the pantry shelf, hand it to me, and answer a question."
    tasks: [["find_person_in_room", ["tobias", "crib"]], ["update_object_location", ["screwdriver", "pantry_shelf"]], ["get_object", ["screwdriver", "pantry_shelf"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["screwdriver", "current_loc"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Could you find Tobias at the crib, then take the screwdriver from the pantry shelf, hand it to me, and answer a question?"}
      - {level: 3, styles: [casual_verb], text: "find Tobias at the crib, grab me the screwdriver off the pantry shelf, then answer a question"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "pick up the mug from the recycling bin, go to the coffee table, and bring it to Zoe."
    tasks: [["update_object_location", ["mug", "recycling_bin"]], ["get_object", ["mug", "recycling_bin"]], ["find_person_in_room", ["zoe", "coffee_table"]], ["handover_object", ["mug"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please pick up the mug from the recycling bin, go to the coffee table, and bring it to Zoe there."}
      - {level: 3, styles: [casual_verb], text: "take the mug from the recycling bin over to Zoe at the coffee table"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "answer the quiz of the person pointing to the left in the scullery"
    structure: answerToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "scullery", "pointing_left"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Would you kindly locate the person who is pointing to the left in the scullery and answer the quiz they give you?"}
      - {level: 2, styles: [reorder, contraction], text: "In the scullery there's a person pointing to the left; answer their quiz."}
      - {level: 3, styles: [split, contraction], text: "There's a person pointing to the left in the scullery. Answer their quiz."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "bring me an orange juice from the fruit bowl stand"
    structure: bringMeObjFromPlcmt
    tasks: [["update_object_location", ["orange_juice", "fruit_bowl_stand"]], ["get_object", ["orange_juice", "fruit_bowl_stand"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["orange_juice", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to bring me an orange juice from the fruit bowl stand, please."}
      - {level: 2, styles: [reorder, casual_verb], text: "From the fruit bowl stand, grab an orange juice and bring it over to me."}
      - {level: 3, styles: [filler, casual_verb, polite], text: "um, can you grab me an orange juice off the fruit bowl stand?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me how many people in the sun lounge are wearing orange blouses"
    structure: countClothPrsInRoom
    tasks: [["count_people", ["sun_lounge", "orange", "blouse"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you be so kind as to count the people in the sun lounge who are wearing orange blouses and tell me the number?"}
      - {level: 2, styles: [question], text: "How many people in the sun lounge are wearing orange blouses?"}
      - {level: 3, styles: [question, filler], text: "okay so how many people are wearing orange blouses in the sun lounge?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me how many cleaning supplies there are on the spice rack"
    structure: countObjOnPlcmt
    tasks: [["count_objects", ["cleaning", "spice_rack"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, relative], text: "I'd like you to count the cleaning supplies that are on the spice rack and tell me how many there are."}
      - {level: 2, styles: [question], text: "How many cleaning supplies are there on the spice rack?"}
      - {level: 3, styles: [question, ellipsis], text: "how many cleaning supplies on the spice rack?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me how many waving persons are in the nursery"
    structure: countPrsInRoom
    tasks: [["count_people", ["nursery", "waving"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please let me know how many persons who are waving can be found in the nursery."}
      - {level: 2, styles: [question, described], text: "How many people are waving in the nursery?"}
      - {level: 3, styles: [ellipsis, punctuation, question], text: "nursery: how many waving people?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "follow ingrid from the spice rack to the nursery"
    structure: followNameFromBeacToRoom
    tasks: [["find_person_in_room", ["ingrid", "spice_rack"]], ["follow_person", ["ingrid", "nursery"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Ingrid, who is at the spice rack, is heading to the nursery; would you kindly follow her there?"}
      - {level: 2, styles: [reorder, pronoun], text: "Starting from the spice rack, follow Ingrid until she reaches the nursery."}
      - {level: 3, styles: [casual_verb], text: "go after ingrid from the spice rack to the nursery"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "follow the person raising their left arm at the wash basin"
    structure: followPrsAtLoc
    tasks: [["find_person_in_room", ["man", "wash_basin", "raising_left_arm"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please follow the person who is raising their left arm at the wash basin."}
      - {level: 2, styles: [reorder], text: "At the wash basin there is a person raising their left arm; follow them."}
      - {level: 3, styles: [question, split, contraction], text: "See the person raising their left arm at the wash basin? Follow 'em."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "lead the person wearing a orange t shirt from the piano to the scullery"
    structure: guideClothPrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "piano", "orange", "t_shirt"]], ["guide_person", ["man", "scullery"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would appreciate it if you could lead the person who is wearing an orange t shirt from the piano to the scullery."}
      - {level: 2, styles: [reorder], text: "From the piano, lead the person wearing an orange t shirt over to the scullery."}
      - {level: 3, styles: [casual_verb, described], text: "take the person in the orange t shirt from the piano to the scullery"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "escort oliver from the recycling bin to the wash basin"
    structure: guideNameFromBeacToBeac
    tasks: [["find_person_in_room", ["oliver", "recycling_bin"]], ["guide_person", ["oliver", "wash_basin"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you kindly escort Oliver, who is at the recycling bin, to the wash basin?"}
      - {level: 2, styles: [split, contraction, pronoun, polite, casual_verb], text: "Oliver's at the recycling bin. Please walk him to the wash basin."}
      - {level: 3, styles: [casual_verb], text: "walk oliver from the recycling bin over to the wash basin"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "lead the lying person from the tool chest to the window sill"
    structure: guidePrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "tool_chest", "lying"]], ["guide_person", ["man", "window_sill"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please guide the person who is lying at the tool chest to the window sill."}
      - {level: 2, styles: [split, contraction, described], text: "There's a person lying by the tool chest. Lead them to the window sill."}
      - {level: 3, styles: [casual_verb], text: "take the lying person from the tool chest to the window sill"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "meet ingrid at the crib then find them in the laundry"
    structure: meetNameAtLocThenFindInRm
    tasks: [["meet_person", ["ingrid", "crib"]], ["find_person_in_room", ["ingrid", "laundry"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "First, please meet Ingrid at the crib; afterwards, locate her again in the laundry."}
      - {level: 2, styles: [split, pronoun], text: "Meet Ingrid at the crib. After that, look for her in the laundry."}
      - {level: 3, styles: [casual_verb, pronoun], text: "meet ingrid at the crib, then track her down in the laundry"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell what day is tomorrow to the person raising their right arm in the sun lounge"
    structure: talkInfoToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "sun_lounge", "raising_right_arm"]], ["wait_for_user_instruction", ["what_day_is_tomorrow"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Could you please tell the person who is raising their right arm in the sun lounge what day is tomorrow?"}
      - {level: 2, styles: [reorder], text: "In the sun lounge, find the person raising their right arm and tell them what day is tomorrow."}
      - {level: 3, styles: [question, contraction, punctuation, ellipsis], text: "person raising their right arm in the sun lounge? tell 'em what day is tomorrow."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me what is the heaviest fruit on the fruit bowl stand"
    structure: tellCatPropOnPlcmt
    tasks: [["tell_extreme_object", ["heaviest", "fruit_bowl_stand", "fruits"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to identify the heaviest fruit on the fruit bowl stand and tell me what it is."}
      - {level: 2, styles: [question], text: "Which fruit on the fruit bowl stand is the heaviest?"}
      - {level: 3, styles: [question, contraction], text: "what's the heaviest fruit on the fruit bowl stand?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me what is the smallest object on the coffee table"
    structure: tellObjPropOnPlcmt
    tasks: [["tell_extreme_object", ["smallest", "coffee_table"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you mind looking at the objects that are on the coffee table and telling me which one is the smallest?"}
      - {level: 2, styles: [reorder, question], text: "On the coffee table, which object is the smallest?"}
      - {level: 3, styles: [ellipsis, punctuation, question], text: "smallest object on the coffee table - what is it?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell the name of the person at the coffee table to the person at the spice rack"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [["tell_person_info", ["name", "coffee_table", "spice_rack"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please find out the name of the person who is at the coffee table and then tell it to the person who is at the spice rack."}
      - {level: 2, styles: [split], text: "Ask the person at the coffee table for their name. Then tell the person at the spice rack what it is."}
      - {level: 3, styles: [casual_verb], text: "get the name of the person at the coffee table and pass it on to the person at the spice rack"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me the pose of the person at the chopping block"
    structure: tellPrsInfoInLoc
    tasks: [["tell_person_info", ["pose", "chopping_block"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Could you let me know the pose of the person who is at the chopping block?"}
      - {level: 2, styles: [question], text: "What pose is the person at the chopping block in?"}
      - {level: 3, styles: [question, contraction, punctuation], text: "the person at the chopping block -- what's their pose?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a teddy bear in the laundry then grasp it and deliver it to me"
    structure: findObjInRoom+takeObj+deliverObjToMe
    tasks: [["update_object_location", ["teddy_bear", "laundry"]], ["get_object", ["teddy_bear", "laundry"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["teddy_bear", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, casual_verb], text: "I'd like you to find a teddy bear in the laundry, pick it up, and then deliver it to me."}
      - {level: 2, styles: [reorder, casual_verb], text: "In the laundry, look for a teddy bear, grab it and bring it back to me."}
      - {level: 3, styles: [filler, casual_verb], text: "okay so, find me a teddy bear in the laundry and bring it here"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a mineral water in the nursery then get it and bring it to zoe in the scullery"
    structure: findObjInRoom+takeObj+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["mineral_water", "nursery"]], ["get_object", ["mineral_water", "nursery"]], ["find_person_in_room", ["zoe", "scullery"]], ["handover_object", ["mineral_water"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you please search the nursery for a mineral water, collect it, and bring it to Zoe, who is in the scullery?"}
      - {level: 2, styles: [split, casual_verb], text: "There should be a mineral water in the nursery. Get it and hand it to Zoe in the scullery."}
      - {level: 3, styles: [casual_verb], text: "grab a mineral water from the nursery and take it to zoe in the scullery"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate a detergent in the laundry then fetch it and give it to the lying person in the nursery"
    structure: findObjInRoom+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["detergent", "laundry"]], ["get_object", ["detergent", "laundry"]], ["find_person_in_room", ["man", "nursery", "lying"]], ["handover_object", ["detergent"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please locate a detergent in the laundry, fetch it, and give it to the person who is lying in the nursery."}
      - {level: 2, styles: [reorder, contraction, casual_verb], text: "Once you've found a detergent in the laundry and picked it up, give it to the lying person in the nursery."}
      - {level: 3, styles: [casual_verb, described], text: "find a detergent in the laundry and hand it to the person lying down in the nursery"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a tape measure in the workshop then get it and throw it in the trash"
    structure: findObjInRoom+takeObj+putObjInTrash
    tasks: [["update_object_location", ["tape_measure", "workshop"]], ["get_object", ["tape_measure", "workshop"]], ["put_object_in_location", ["recycling_bin", "tape_measure"]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb], text: "Would you mind looking for a tape measure in the workshop, picking it up, and throwing it in the trash?"}
      - {level: 2, styles: [reorder, split, contraction], text: "In the workshop there's a tape measure. Get it and throw it in the trash."}
      - {level: 3, styles: [casual_verb], text: "find a tape measure in the workshop and chuck it in the trash"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate a sitting person in the nursery and follow them"
    structure: findPrsInRoom+followPrs
    tasks: [["find_person_in_room", ["man", "nursery", "sitting"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "I would like you to locate a person who is sitting in the nursery and then follow them."}
      - {level: 2, styles: [reorder], text: "In the nursery, find a sitting person and follow them wherever they go."}
      - {level: 3, styles: [described, casual_verb], text: "find a person sitting in the nursery and go after them"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a person pointing to the left in the sun lounge and follow them to the scullery"
    structure: findPrsInRoom+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "sun_lounge", "pointing_left"]], ["follow_person", ["man", "scullery"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, casual_verb], text: "Could you search the sun lounge for a person who is pointing to the left and follow them to the scullery?"}
      - {level: 2, styles: [split], text: "Look for a person pointing to the left in the sun lounge. Then follow them to the scullery."}
      - {level: 3, styles: [filler, casual_verb], text: "um find the person pointing to the left in the sun lounge and tail them to the scullery"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a waving person in the scullery and lead them to the sun lounge"
    structure: findPrsInRoom+guidePrsToBeacon
    tasks: [["find_person_in_room", ["man", "scullery", "waving"]], ["guide_person", ["man", "sun_lounge"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please look for a person who is waving in the scullery and lead them to the sun lounge."}
      - {level: 2, styles: [reorder], text: "In the scullery, find the waving person and guide them to the sun lounge."}
      - {level: 3, styles: [casual_verb], text: "take the waving person in the scullery over to the sun lounge"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a person pointing to the right in the scullery and tell the day of the month"
    structure: findPrsInRoom+talkInfo
    tasks: [["find_person_in_room", ["man", "scullery", "pointing_right"]], ["wait_for_user_instruction", ["the_day_of_the_month"]]]
    rewordings:
      - {level: 1, styles: [polite, contraction, relative], text: "I'd like you to look for a person who is pointing to the right in the scullery and tell them the day of the month."}
      - {level: 2, styles: [split], text: "Find a person pointing to the right in the scullery. Tell them the day of the month."}
      - {level: 3, styles: [ellipsis, punctuation], text: "person pointing to the right in the scullery: tell them the day of the month"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the workbench then look for a scrub brush and grasp it and give it to me"
    structure: goToLoc+findObj+takeObj+deliverObjToMe
    tasks: [["update_object_location", ["scrub_brush", "workbench"]], ["get_object", ["scrub_brush", "workbench"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["scrub_brush", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, casual_verb], text: "Please proceed to the workbench, look for a scrub brush there, pick it up, and give it to me."}
      - {level: 2, styles: [contraction, punctuation, casual_verb], text: "There's a scrub brush at the workbench -- find it, grab it and give it to me."}
      - {level: 3, styles: [casual_verb], text: "head to the workbench and grab me a scrub brush"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the scullery then locate a scrub brush and take it and deliver it to the waving person in the sun lounge"
    structure: goToLoc+findObj+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["scrub_brush", "scullery"]], ["get_object", ["scrub_brush", "scullery"]], ["find_person_in_room", ["man", "sun_lounge", "waving"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Would you please navigate to the scullery, locate a scrub brush, take it, and deliver it to the person who is waving in the sun lounge?"}
      - {level: 2, styles: [split, casual_verb], text: "Head to the scullery and find a scrub brush. Then bring it to the waving person in the sun lounge."}
      - {level: 3, styles: [casual_verb, described], text: "grab a scrub brush from the scullery and hand it to the person waving in the sun lounge"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the pantry shelf then look for a building blocks and get it and place it on the spice rack"
    structure: goToLoc+findObj+takeObj+placeObjOnPlcmt
    tasks: [["update_object_location", ["building_blocks", "pantry_shelf"]], ["get_object", ["building_blocks", "pantry_shelf"]], ["put_object_in_location", ["spice_rack", "building_blocks"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the pantry shelf, look for the building blocks, take them, and place them on the spice rack."}
      - {level: 2, styles: [reorder], text: "At the pantry shelf, look for building blocks; once you have them, put them on the spice rack."}
      - {level: 3, styles: [casual_verb], text: "move the building blocks from the pantry shelf to the spice rack"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the console table then look for the waving person and answer a question"
    structure: goToLoc+findPrs+answerQuestion
    tasks: [["find_person_in_room", ["man", "console_table", "waving"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Could you navigate to the console table, find the person who is waving there, and answer a question for them?"}
      - {level: 2, styles: [split], text: "Go to the console table. The waving person there has a question, so answer it."}
      - {level: 3, styles: [filler, casual_verb], text: "uh, head to the console table, find the waving person and answer a question"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the tool chest then look for the lying person and follow them to the window sill"
    structure: goToLoc+findPrs+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "tool_chest", "lying"]], ["follow_person", ["man", "window_sill"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly go to the tool chest, look for the person who is lying there, and follow them to the window sill."}
      - {level: 2, styles: [reorder, contraction], text: "Once you're at the tool chest, look for the lying person and follow them to the window sill."}
      - {level: 3, styles: [casual_verb, reorder], text: "at the tool chest, find the lying person and tag along to the window sill"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the window sill then meet pedro and answer a quiz"
    structure: goToLoc+meetName+answerQuestion
    tasks: [["meet_person", ["pedro", "window_sill"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to the window sill, meet Pedro, and answer the quiz he gives you."}
      - {level: 2, styles: [relative, pronoun], text: "Pedro, who is at the window sill, has a quiz for you; go meet him and answer it."}
      - {level: 3, styles: [contraction, split, pronoun], text: "Pedro's at the window sill. Meet him and answer his quiz."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the sun lounge then meet mary ann and follow them"
    structure: goToLoc+meetName+followPrs
    tasks: [["meet_person", ["mary_ann", "sun_lounge"]], ["follow_person", ["mary_ann"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I would like you to navigate to the sun lounge, meet Mary Ann there, and then follow her."}
      - {level: 2, styles: [reorder, pronoun], text: "Mary Ann is in the sun lounge; go there, meet her and follow her."}
      - {level: 3, styles: [filler, casual_verb, pronoun], text: "okay so head to the sun lounge, meet Mary Ann and just follow her around"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the gallery then meet kenji and guide them to the laundry"
    structure: goToLoc+meetName+guidePrsToBeacon
    tasks: [["meet_person", ["kenji", "gallery"]], ["guide_person", ["kenji", "laundry"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Would you mind going to the gallery, meeting Kenji, and guiding him to the laundry?"}
      - {level: 2, styles: [split, pronoun, casual_verb], text: "Go to the gallery and meet Kenji. Then show him the way to the laundry."}
      - {level: 3, styles: [casual_verb, pronoun], text: "meet kenji in the gallery and take him to the laundry"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the piano then meet tobias and tell something about yourself"
    structure: goToLoc+meetName+talkInfo
    tasks: [["meet_person", ["tobias", "piano"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please navigate to the piano, meet Tobias, and tell him something about yourself."}
      - {level: 2, styles: [relative, pronoun], text: "Go meet Tobias, who is at the piano, and tell him something about yourself."}
      - {level: 3, styles: [contraction, pronoun], text: "Tobias is at the piano, go meet him and tell him something about yourself, 'kay?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "greet the person wearing a gray jacket in the scullery and answer a quiz"
    structure: greetClothDscInRm+answerQuestion
    tasks: [["find_person_in_room", ["man", "scullery", "gray", "jacket"]], ["greet_person", ["man"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please greet the person who is wearing a gray jacket in the scullery and answer a quiz for them."}
      - {level: 2, styles: [reorder, casual_verb], text: "In the scullery, say hello to the person wearing a gray jacket, then answer a quiz."}
      - {level: 3, styles: [described, casual_verb], text: "say hi to the person in the gray jacket in the scullery and answer their quiz"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say hello to the person wearing a white blouse in the laundry and follow them to the window sill"
    structure: greetClothDscInRm+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "laundry", "white", "blouse"]], ["greet_person", ["man"]], ["follow_person", ["man", "window_sill"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Could you greet the person who is wearing a white blouse in the laundry and then follow them to the window sill?"}
      - {level: 2, styles: [split], text: "Say hello to the person wearing a white blouse in the laundry. After that, follow them to the window sill."}
      - {level: 3, styles: [described, ellipsis, punctuation, casual_verb], text: "person in the white blouse in the laundry -- say hi, then follow them to the window sill!"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "introduce yourself to grace in the laundry and lead them to the breakfast bar"
    structure: greetNameInRm+guidePrsToBeacon
    tasks: [["find_person_in_room", ["grace", "laundry"]], ["greet_person", ["grace"]], ["guide_person", ["grace", "breakfast_bar"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please introduce yourself to Grace, who is in the laundry, and then lead her to the breakfast bar."}
      - {level: 2, styles: [reorder, pronoun], text: "In the laundry, introduce yourself to Grace and guide her to the breakfast bar."}
      - {level: 3, styles: [casual_verb, pronoun], text: "go introduce yourself to grace in the laundry and take her to the breakfast bar"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say hello to pedro in the workshop and say your teams country"
    structure: greetNameInRm+talkInfo
    tasks: [["find_person_in_room", ["pedro", "workshop"]], ["greet_person", ["pedro"]], ["wait_for_user_instruction", ["your_teams_country"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "When you find Pedro in the workshop, please greet him and tell him your teams country."}
      - {level: 2, styles: [split, pronoun], text: "Pedro is in the workshop. Say hello to him and then say your teams country."}
      - {level: 3, styles: [casual_verb, punctuation, pronoun], text: "hey - say hi to Pedro in the workshop & tell him your teams country"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "meet zoe in the sun lounge and follow them"
    structure: meetPrsAtBeac+followPrs
    tasks: [["meet_person", ["zoe", "sun_lounge"]], ["follow_person", ["zoe"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I would like you to meet Zoe in the sun lounge and follow her afterwards."}
      - {level: 2, styles: [relative, pronoun], text: "Meet Zoe, who is in the sun lounge, and follow her."}
      - {level: 3, styles: [contraction, split, pronoun], text: "Zoe's in the sun lounge. Meet her and follow her."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "meet oliver in the laundry and tell what day is today"
    structure: meetPrsAtBeac+talkInfo
    tasks: [["meet_person", ["oliver", "laundry"]], ["wait_for_user_instruction", ["what_day_is_today"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Would you please meet Oliver in the laundry and tell him what day is today?"}
      - {level: 2, styles: [reorder, pronoun], text: "In the laundry, meet Oliver and tell him what day is today."}
      - {level: 3, styles: [ellipsis, punctuation, pronoun], text: "oliver, laundry -- meet him, tell him what day is today"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get a rubber duck from the wash basin and give it to the person raising their left arm in the scullery"
    structure: takeObjFromPlcmt+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["rubber_duck", "wash_basin"]], ["get_object", ["rubber_duck", "wash_basin"]], ["find_person_in_room", ["man", "scullery", "raising_left_arm"]], ["handover_object", ["rubber_duck"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you mind getting a rubber duck from the wash basin and giving it to the person who is raising their left arm in the scullery?"}
      - {level: 2, styles: [reorder], text: "From the wash basin, take a rubber duck and bring it to the person raising their left arm in the scullery."}
      - {level: 3, styles: [casual_verb], text: "grab a rubber duck off the wash basin and hand it to the person raising their left arm in the scullery"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get a kiwi from the counter and place it on the fruit bowl stand"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [["update_object_location", ["kiwi", "counter"]], ["get_object", ["kiwi", "counter"]], ["put_object_in_location", ["fruit_bowl_stand", "kiwi"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please take a kiwi from the counter and place it on the fruit bowl stand."}
      - {level: 2, styles: [relative], text: "Take a kiwi that is on the counter and put it on the fruit bowl stand."}
      - {level: 3, styles: [casual_verb], text: "move a kiwi from the counter to the fruit bowl stand"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp a building blocks from the coffee table and throw it in the trash"
    structure: takeObjFromPlcmt+putObjInTrash
    tasks: [["update_object_location", ["building_blocks", "coffee_table"]], ["get_object", ["building_blocks", "coffee_table"]], ["put_object_in_location", ["recycling_bin", "building_blocks"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, casual_verb], text: "Could you pick up the building blocks that are on the coffee table and throw them in the trash?"}
      - {level: 2, styles: [reorder], text: "From the coffee table, take the building blocks and throw them in the trash."}
      - {level: 3, styles: [casual_verb], text: "toss the building blocks from the coffee table in the trash"}
