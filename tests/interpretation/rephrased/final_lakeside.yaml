# Held-out set: rewordings, at the three levels of the 2026 rule, of generated commands (the
# thesis grammar, 2016 Category I, the 2024-2026 set) in the lakeside test arena, drawn with
# seeds no other set uses, with the task list of the command each rewords.
#
# Each item keeps the generated command word for word with the task list the generator gave it;
# its three rewordings follow the rule's order: level 1 the most complex or formal, level 2
# simpler, level 3 the simplest and most natural. Every rewording keeps the objects, categories,
# placements, rooms, names, descriptions of people and the things to say of the original, and
# asks for the same tasks in the same order. The styles list names the kinds of change used.
# This set is for measuring only: do not tune the interpreter to it.
items:
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the building blocks from the console table and carry it to the breakfast bar"
    tasks: [["update_object_location", ["building_blocks", "console_table"]], ["get_object", ["building_blocks", "console_table"]], ["put_object_in_location", ["breakfast_bar", "building_blocks"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Would you please take the building blocks that are on the console table and carry them over to the breakfast bar?"}
      - {level: 2, styles: [reorder], text: "From the console table, take the building blocks and carry them to the breakfast bar."}
      - {level: 3, styles: [casual_verb, contraction], text: "Grab the building blocks off the console table and bring 'em to the breakfast bar."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the scrub brush from the spice rack and take it to the pantry shelf"
    tasks: [["update_object_location", ["scrub_brush", "spice_rack"]], ["get_object", ["scrub_brush", "spice_rack"]], ["put_object_in_location", ["pantry_shelf", "scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "I would like you to grasp the scrub brush from the spice rack. Once you have it, please take it to the pantry shelf."}
      - {level: 2, styles: [punctuation], text: "Grasp the scrub brush from the spice rack, then take it to the pantry shelf."}
      - {level: 3, styles: [casual_verb], text: "Move the scrub brush from the spice rack over to the pantry shelf."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the tape measure from the recycling bin and deliver it to the window sill"
    tasks: [["update_object_location", ["tape_measure", "recycling_bin"]], ["get_object", ["tape_measure", "recycling_bin"]], ["put_object_in_location", ["window_sill", "tape_measure"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly retrieve the tape measure that has ended up in the recycling bin and deliver it to the window sill."}
      - {level: 2, styles: [question, casual_verb], text: "Can you get the tape measure out of the recycling bin and drop it off at the window sill?"}
      - {level: 3, styles: [filler, casual_verb], text: "Okay, fish the tape measure out of the recycling bin and stick it on the window sill."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the scrub brush from the tool chest and deliver it to Mary Ann in the workshop"
    tasks: [["update_object_location", ["scrub_brush", "tool_chest"]], ["get_object", ["scrub_brush", "tool_chest"]], ["find_person_in_room", ["mary_ann", "workshop"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Your task is to pick up the scrub brush from the tool chest and hand it over to Mary Ann, who is in the workshop."}
      - {level: 2, styles: [reorder, pronoun], text: "Mary Ann in the workshop needs the scrub brush from the tool chest; pick it up and deliver it to her."}
      - {level: 3, styles: [casual_verb, contraction, punctuation], text: "Grab the scrub brush from the tool chest and give it to Mary Ann — she's in the workshop."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the tape measure from the coffee table and bring it to Kenji which is in the gallery"
    tasks: [["update_object_location", ["tape_measure", "coffee_table"]], ["get_object", ["tape_measure", "coffee_table"]], ["find_person_in_room", ["kenji", "gallery"]], ["handover_object", ["tape_measure"]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Could you kindly fetch the tape measure from the coffee table and bring it to Kenji, who can be found in the gallery?"}
      - {level: 2, styles: [split], text: "Get the tape measure from the coffee table. Then bring it to Kenji in the gallery."}
      - {level: 3, styles: [ellipsis, polite], text: "Tape measure from the coffee table to Kenji in the gallery, please."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the scrub brush from the piano and carry it to Lucia at the sun lounge"
    tasks: [["update_object_location", ["scrub_brush", "piano"]], ["get_object", ["scrub_brush", "piano"]], ["find_person_in_room", ["lucia", "sun_lounge"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would ask that you take the scrub brush resting on the piano and carry it to Lucia, who is waiting at the sun lounge."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "Lucia is at the sun lounge — take the scrub brush from the piano and carry it to her."}
      - {level: 3, styles: [casual_verb, reorder], text: "Bring Lucia in the sun lounge the scrub brush from the piano."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the tape measure from the chopping block and take it to Grace which is in the laundry"
    tasks: [["update_object_location", ["tape_measure", "chopping_block"]], ["get_object", ["tape_measure", "chopping_block"]], ["find_person_in_room", ["grace", "laundry"]], ["handover_object", ["tape_measure"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "It would be appreciated if you collected the tape measure from the chopping block and took it to Grace, who is currently in the laundry."}
      - {level: 2, styles: [question, ellipsis], text: "Would you take the tape measure from the chopping block to Grace in the laundry?"}
      - {level: 3, styles: [casual_verb, contraction], text: "Nab the tape measure off the chopping block and run it over to Grace; she's in the laundry."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the banana from the wash basin and take it to me"
    tasks: [["update_object_location", ["banana", "wash_basin"]], ["get_object", ["banana", "wash_basin"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["banana", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to pick up the banana from the wash basin and bring it back to me?"}
      - {level: 2, styles: [relative, contraction], text: "Take the banana that's on the wash basin and bring it to me."}
      - {level: 3, styles: [filler, casual_verb], text: "Hey, grab me the banana from the wash basin."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the tape measure from the recycling bin and deliver it to me"
    tasks: [["update_object_location", ["tape_measure", "recycling_bin"]], ["get_object", ["tape_measure", "recycling_bin"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["tape_measure", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, split, pronoun], text: "There is a tape measure in the recycling bin. Please retrieve it and deliver it to me."}
      - {level: 2, styles: [reorder], text: "From the recycling bin, get the tape measure and give it to me."}
      - {level: 3, styles: [question, casual_verb], text: "Can you get me the tape measure out of the recycling bin?"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the scrub brush from the workbench and bring it to me"
    tasks: [["update_object_location", ["scrub_brush", "workbench"]], ["get_object", ["scrub_brush", "workbench"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["scrub_brush", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please fetch the scrub brush which has been left on the workbench and bring it here to me."}
      - {level: 2, styles: [question], text: "Could you get the scrub brush from the workbench and bring it over to me?"}
      - {level: 3, styles: [casual_verb], text: "Bring me the scrub brush off the workbench."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get into the scullery and find the building blocks"
    tasks: [["update_object_location", ["building_blocks", "scullery"]], ["get_object", ["building_blocks", "scullery"]]]
    rewordings:
      - {level: 1, styles: [polite, split, pronoun], text: "Please make your way into the scullery. Once there, locate the building blocks."}
      - {level: 2, styles: [reorder, ellipsis], text: "In the scullery, find the building blocks."}
      - {level: 3, styles: [question, casual_verb], text: "Can you head into the scullery and look for the building blocks?"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "reach the nursery and look for the scrub brush"
    tasks: [["update_object_location", ["scrub_brush", "nursery"]], ["get_object", ["scrub_brush", "nursery"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly proceed to the nursery and search for the scrub brush, which should be somewhere in that room."}
      - {level: 2, styles: [punctuation], text: "Go to the nursery; look for the scrub brush."}
      - {level: 3, styles: [filler, casual_verb], text: "So, pop over to the nursery and hunt down the scrub brush."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get into the workshop and look for the tape measure"
    tasks: [["update_object_location", ["tape_measure", "workshop"]], ["get_object", ["tape_measure", "workshop"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would appreciate it if you could enter the workshop and search for the tape measure."}
      - {level: 2, styles: [reorder, pronoun], text: "The tape measure is in the workshop; go in there and find it."}
      - {level: 3, styles: [question, ellipsis], text: "Can you find the tape measure in the workshop?"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a person in the gallery and follow her"
    tasks: [["update_object_location", ["man", "gallery"]], ["get_object", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please locate a person in the gallery. After you have found her, follow her."}
      - {level: 2, styles: [reorder], text: "In the gallery, find a person and follow her."}
      - {level: 3, styles: [contraction, ellipsis, punctuation], text: "There's a person in the gallery — find her and follow."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a person in the sun lounge and follow her to the gallery"
    tasks: [["update_object_location", ["man", "sun_lounge"]], ["get_object", ["man", "gallery"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "You are asked to search for a person who is in the sun lounge and then follow her all the way to the gallery."}
      - {level: 2, styles: [question], text: "Could you look for a person in the sun lounge and follow her to the gallery?"}
      - {level: 3, styles: [casual_verb], text: "Find a person in the sun lounge and trail her to the gallery."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a person in the workshop and follow her to the sun lounge"
    tasks: [["update_object_location", ["man", "workshop"]], ["get_object", ["man", "sun_lounge"]]]
    rewordings:
      - {level: 1, styles: [split, polite, pronoun], text: "There should be a person in the workshop. Please find her, then follow her until you reach the sun lounge."}
      - {level: 2, styles: [reorder, punctuation], text: "In the workshop, look for a person, then follow her to the sun lounge."}
      - {level: 3, styles: [casual_verb], text: "Spot a person in the workshop and follow her over to the sun lounge."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the workshop, look for a person and follow her"
    tasks: [["update_object_location", ["man", "workshop"]], ["get_object", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, split, pronoun], text: "Please proceed to the workshop. There, look for a person and follow her."}
      - {level: 2, styles: [casual_verb, contraction], text: "Head to the workshop, find a person, and follow her wherever she's going."}
      - {level: 3, styles: [filler, ellipsis], text: "Uh, go to the workshop, look for a person, follow her."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get into the sun lounge, find a person and follow her to the workshop"
    tasks: [["update_object_location", ["man", "sun_lounge"]], ["get_object", ["man", "workshop"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Would you please enter the sun lounge, find a person who is there, and follow her to the workshop?"}
      - {level: 2, styles: [split], text: "Go into the sun lounge and find a person. Follow her to the workshop."}
      - {level: 3, styles: [casual_verb], text: "Hop into the sun lounge, find a person and tail her to the workshop."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "reach the workshop, find a person and say the name of your team"
    tasks: [["find_person_in_room", ["workshop"]], ["wait_for_user_instruction", ["the_name_of_your_team"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please go to the workshop and find a person. When you have found them, say the name of your team."}
      - {level: 2, styles: [reorder, relative], text: "Say the name of your team to a person you find in the workshop."}
      - {level: 3, styles: [casual_verb, contraction], text: "Head to the workshop, find a person and tell 'em the name of your team."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the scullery, find a person and speak what day is tomorrow"
    tasks: [["find_person_in_room", ["scullery"]], ["wait_for_user_instruction", ["what_day_is_tomorrow"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly go to the scullery, locate a person there, and inform them what day is tomorrow."}
      - {level: 2, styles: [split], text: "Go to the scullery. Find a person and say what day is tomorrow."}
      - {level: 3, styles: [question, casual_verb], text: "Could you pop into the scullery, find a person and tell them what day is tomorrow?"}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "reach the sun lounge, look for a person and speak what time is it"
    tasks: [["find_person_in_room", ["sun_lounge"]], ["wait_for_user_instruction", ["what_time_is_it"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I need you to go to the sun lounge, look for a person who is there, and tell them what time is it."}
      - {level: 2, styles: [contraction, punctuation], text: "Once you're in the sun lounge, look for a person — then say what time is it."}
      - {level: 3, styles: [filler, casual_verb], text: "Okay, head to the sun lounge, find a person, and tell them what time is it."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the laundry, look for a person and answer a question"
    tasks: [["find_person_in_room", ["laundry"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, split, relative], text: "Please navigate to the laundry and search for a person. When you find them, answer a question that they ask you."}
      - {level: 2, styles: [reorder], text: "In the laundry, look for a person and answer a question."}
      - {level: 3, styles: [casual_verb, contraction], text: "Head to the laundry, find a person and answer a question they've got."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a person in the scullery and say the date"
    tasks: [["find_person_in_room", ["scullery"]], ["wait_for_user_instruction", ["the_date"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please find a person who is in the scullery and tell them the date."}
      - {level: 2, styles: [question], text: "Could you find a person in the scullery and say the date?"}
      - {level: 3, styles: [reorder, ellipsis], text: "Tell a person in the scullery the date."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a person in the laundry and say the time"
    tasks: [["find_person_in_room", ["laundry"]], ["wait_for_user_instruction", ["the_time"]]]
    rewordings:
      - {level: 1, styles: [split, polite, pronoun], text: "There is a person in the laundry. Please find them and say the time."}
      - {level: 2, styles: [contraction, casual_verb], text: "Find a person in the laundry and let them know the time, that's all."}
      - {level: 3, styles: [filler, casual_verb, ellipsis], text: "Just go tell a person in the laundry the time."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find the calling person in the nursery and follow her"
    tasks: [["update_object_location", ["man_call", "nursery"]], ["get_object", ["man_call"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please locate the calling person, who is in the nursery, and follow her."}
      - {level: 2, styles: [reorder], text: "In the nursery, find the calling person and follow her."}
      - {level: 3, styles: [casual_verb], text: "Find the calling person in the nursery and go after her."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find the calling person in the nursery and follow her to the scullery"
    tasks: [["update_object_location", ["man_call", "nursery"]], ["get_object", ["man_call", "scullery"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please find the calling person in the nursery and then follow her into the scullery?"}
      - {level: 2, styles: [split], text: "Find the calling person in the nursery. Follow her to the scullery."}
      - {level: 3, styles: [casual_verb], text: "Spot the calling person in the nursery and trail her to the scullery."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the gallery and follow her to the sun lounge"
    tasks: [["update_object_location", ["man_call", "gallery"]], ["get_object", ["man_call", "sun_lounge"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly search for the calling person who is in the gallery and follow her to the sun lounge."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "The calling person in the gallery — look for her, then follow her to the sun lounge."}
      - {level: 3, styles: [contraction, punctuation], text: "Find the calling person in the gallery; you'll follow her to the sun lounge."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find the calling person in the scullery and say your name"
    tasks: [["find_person_in_room", ["man_call", "scullery"]], ["wait_for_user_instruction", ["your_name"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please find the calling person in the scullery. When you reach her, say your name."}
      - {level: 2, styles: [reorder], text: "Say your name to the calling person in the scullery once you find her."}
      - {level: 3, styles: [casual_verb, contraction], text: "Go find the calling person in the scullery and tell 'em your name."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the workshop and say the day of the month"
    tasks: [["find_person_in_room", ["man_call", "workshop"]], ["wait_for_user_instruction", ["the_day_of_the_month"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to look for the calling person who is in the workshop and tell her the day of the month."}
      - {level: 2, styles: [question], text: "Can you look for the calling person in the workshop and say the day of the month?"}
      - {level: 3, styles: [ellipsis, punctuation], text: "Calling person in the workshop — tell her the day of the month."}
  - grammar: thesis
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for the calling person in the sun lounge and answer a question"
    tasks: [["find_person_in_room", ["man_call", "sun_lounge"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, split, relative, pronoun], text: "The calling person is in the sun lounge. Please look for her and answer a question she asks."}
      - {level: 2, styles: [reorder], text: "Answer a question from the calling person in the sun lounge after you look for her."}
      - {level: 3, styles: [filler], text: "So, find the calling person in the sun lounge and answer a question."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for Zoe in the coffee table, answer a question, and look for Kenji in the workbench."
    tasks: [["find_person_in_room", ["zoe", "coffee_table"]], ["wait_for_user_instruction", ["a_question"]], ["find_person_in_room", ["kenji", "workbench"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please look for Zoe at the coffee table and answer a question. Afterwards, look for Kenji at the workbench."}
      - {level: 2, styles: [punctuation], text: "Look for Zoe at the coffee table; answer a question; then look for Kenji at the workbench."}
      - {level: 3, styles: [casual_verb], text: "Find Zoe at the coffee table, answer a question, then go find Kenji at the workbench."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell the day of the month, say what day is tomorrow, and navigate to the window sill."
    tasks: [["wait_for_user_instruction", ["the_day_of_the_month"]], ["wait_for_user_instruction", ["what_day_is_tomorrow"]], ["go_to_location", ["window_sill"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "First, kindly tell the day of the month; then say what day is tomorrow; and finally navigate to the window sill."}
      - {level: 2, styles: [reorder], text: "Before you navigate to the window sill, tell the day of the month and say what day is tomorrow."}
      - {level: 3, styles: [filler, casual_verb], text: "Okay, tell the day of the month, say what day is tomorrow, and then head to the window sill."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate Oliver in the piano, answer a question, and take the mug from the breakfast bar."
    tasks: [["find_person_in_room", ["oliver", "piano"]], ["wait_for_user_instruction", ["a_question"]], ["update_object_location", ["mug", "breakfast_bar"]], ["get_object", ["mug", "breakfast_bar"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to locate Oliver, who is at the piano, answer a question, and then take the mug from the breakfast bar."}
      - {level: 2, styles: [split], text: "Find Oliver at the piano and answer a question. After that, take the mug from the breakfast bar."}
      - {level: 3, styles: [casual_verb], text: "Find Oliver by the piano, answer a question, and snag the mug off the breakfast bar."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the pantry shelf, get the screwdriver, and deliver it to Hugo in the workbench."
    tasks: [["update_object_location", ["screwdriver", "pantry_shelf"]], ["get_object", ["screwdriver", "pantry_shelf"]], ["find_person_in_room", ["hugo", "workbench"]], ["handover_object", ["screwdriver"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the pantry shelf, get the screwdriver that is there, and deliver it to Hugo, who is at the workbench."}
      - {level: 2, styles: [pronoun], text: "Go to the pantry shelf, get the screwdriver there and give it to Hugo at the workbench."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Pick up the screwdriver at the pantry shelf and hand it to Hugo at the workbench."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the recycling bin, take the lemonade, and deliver it on the counter."
    tasks: [["update_object_location", ["lemonade", "recycling_bin"]], ["get_object", ["lemonade", "recycling_bin"]], ["put_object_in_location", ["counter", "lemonade"]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you please go over to the recycling bin, take the lemonade from there, and place it on the counter?"}
      - {level: 2, styles: [split], text: "Go to the recycling bin and take the lemonade. Put it on the counter."}
      - {level: 3, styles: [casual_verb], text: "Pick up the lemonade by the recycling bin and drop it on the counter."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell the day of the month, get the lemonade from the piano, and give it to Pedro in the breakfast bar."
    tasks: [["wait_for_user_instruction", ["the_day_of_the_month"]], ["update_object_location", ["lemonade", "piano"]], ["get_object", ["lemonade", "piano"]], ["find_person_in_room", ["pedro", "breakfast_bar"]], ["handover_object", ["lemonade"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Begin by telling the day of the month, then get the lemonade from the piano and give it to Pedro, who is at the breakfast bar."}
      - {level: 2, styles: [split], text: "Tell the day of the month. Then get the lemonade from the piano and give it to Pedro at the breakfast bar."}
      - {level: 3, styles: [casual_verb, contraction, punctuation], text: "Tell the day of the month, then grab the lemonade off the piano and hand it to Pedro — he's at the breakfast bar."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell the time, get the detergent from the counter, bring it to Zoe in the breakfast bar, and answer a question."
    tasks: [["wait_for_user_instruction", ["the_time"]], ["update_object_location", ["detergent", "counter"]], ["get_object", ["detergent", "counter"]], ["find_person_in_room", ["zoe", "breakfast_bar"]], ["handover_object", ["detergent"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "To begin, please tell the time. Next, get the detergent from the counter and bring it to Zoe at the breakfast bar. Finally, answer a question."}
      - {level: 2, styles: [relative, contraction], text: "Tell the time, then get the detergent from the counter, bring it to Zoe who's at the breakfast bar, and answer a question."}
      - {level: 3, styles: [filler, casual_verb], text: "So tell the time, grab the detergent off the counter, take it to Zoe at the breakfast bar, and answer a question."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say the day of the month, go to the tool chest, and get the saucer from the console table."
    tasks: [["wait_for_user_instruction", ["the_day_of_the_month"]], ["go_to_location", ["tool_chest"]], ["update_object_location", ["saucer", "console_table"]], ["get_object", ["saucer", "console_table"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly say the day of the month, proceed to the tool chest, and afterwards get the saucer from the console table."}
      - {level: 2, styles: [split], text: "Say the day of the month. Go to the tool chest. Then get the saucer from the console table."}
      - {level: 3, styles: [question, casual_verb], text: "Can you say the day of the month, head to the tool chest, and then grab the saucer from the console table?"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate Tobias in the breakfast bar, navigate to the piano, and say your team's affiliation."
    tasks: [["find_person_in_room", ["tobias", "breakfast_bar"]], ["go_to_location", ["piano"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "Please locate Tobias, who is at the breakfast bar; then navigate to the piano and say your team's affiliation."}
      - {level: 2, styles: [split], text: "Find Tobias at the breakfast bar. Then go to the piano and say your team's affiliation."}
      - {level: 3, styles: [casual_verb], text: "Find Tobias at the breakfast bar, head over to the piano and tell your team's affiliation."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the orange juice from the counter, grasp the rubber duck from the tool chest, and give it to Tobias in the chopping block."
    tasks: [["update_object_location", ["orange_juice", "counter"]], ["get_object", ["orange_juice", "counter"]], ["update_object_location", ["rubber_duck", "tool_chest"]], ["get_object", ["rubber_duck", "tool_chest"]], ["find_person_in_room", ["tobias", "chopping_block"]], ["handover_object", ["rubber_duck"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "You are requested to get the orange juice from the counter; after that, grasp the rubber duck from the tool chest and give it to Tobias, who is at the chopping block."}
      - {level: 2, styles: [split], text: "Get the orange juice from the counter. Then take the rubber duck from the tool chest and give it to Tobias at the chopping block."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab the orange juice off the counter and the rubber duck from the tool chest, then hand the rubber duck to Tobias at the chopping block."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the chopping block, take the lemonade, and bring it to me."
    tasks: [["update_object_location", ["lemonade", "chopping_block"]], ["get_object", ["lemonade", "chopping_block"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["lemonade", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly go to the chopping block, take the lemonade, and bring it back to me?"}
      - {level: 2, styles: [pronoun], text: "Go to the chopping block, take the lemonade there, and bring it to me."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Bring me the lemonade at the chopping block."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "pick up the mug from the counter, grasp the detergent from the chopping block, and say a joke."
    tasks: [["update_object_location", ["mug", "counter"]], ["get_object", ["mug", "counter"]], ["update_object_location", ["detergent", "chopping_block"]], ["get_object", ["detergent", "chopping_block"]], ["wait_for_user_instruction", ["a_joke"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please pick up the mug from the counter and grasp the detergent from the chopping block. Once you have both, say a joke."}
      - {level: 2, styles: [punctuation], text: "Pick up the mug from the counter, take the detergent from the chopping block, then say a joke."}
      - {level: 3, styles: [ellipsis, filler], text: "Get the mug off the counter and the detergent off the chopping block, and, like, tell a joke."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the chopping block, take the orange juice from the recycling bin, and grasp the mineral water from the workbench."
    tasks: [["go_to_location", ["chopping_block"]], ["update_object_location", ["orange_juice", "recycling_bin"]], ["get_object", ["orange_juice", "recycling_bin"]], ["update_object_location", ["mineral_water", "workbench"]], ["get_object", ["mineral_water", "workbench"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please first navigate to the chopping block; after that, take the orange juice from the recycling bin and also grasp the mineral water from the workbench."}
      - {level: 2, styles: [split, casual_verb], text: "Go to the chopping block. Take the orange juice from the recycling bin, then grab the mineral water from the workbench."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Head to the chopping block, then get the orange juice from the recycling bin and the mineral water from the workbench."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the hammer from the pantry shelf, navigate to the wash basin, and hand it to Ingrid."
    tasks: [["update_object_location", ["hammer", "pantry_shelf"]], ["get_object", ["hammer", "pantry_shelf"]], ["find_person_in_room", ["ingrid", "wash_basin"]], ["handover_object", ["hammer"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "I need you to grasp the hammer from the pantry shelf, navigate to the wash basin, and hand it to Ingrid, who will be there."}
      - {level: 2, styles: [ellipsis], text: "Take the hammer from the pantry shelf and hand it to Ingrid at the wash basin."}
      - {level: 3, styles: [casual_verb], text: "Fetch the hammer off the pantry shelf, go over to the wash basin and give it to Ingrid."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "pick up the rubber duck from the piano, hand it to me, and grasp the lemonade from the console table."
    tasks: [["update_object_location", ["rubber_duck", "piano"]], ["get_object", ["rubber_duck", "piano"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["rubber_duck", "current_loc"]], ["update_object_location", ["lemonade", "console_table"]], ["get_object", ["lemonade", "console_table"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please pick up the rubber duck from the piano and hand it to me. After that, grasp the lemonade from the console table."}
      - {level: 2, styles: [question, casual_verb], text: "Could you pick up the rubber duck from the piano, give it to me, and then grab the lemonade from the console table?"}
      - {level: 3, styles: [casual_verb], text: "Bring me the rubber duck from the piano, then grab the lemonade off the console table."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the piano, tell the time, and go to the fruit bowl stand."
    tasks: [["go_to_location", ["piano"]], ["wait_for_user_instruction", ["the_time"]], ["go_to_location", ["fruit_bowl_stand"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Kindly make your way to the piano, tell the time there, and then proceed to the fruit bowl stand."}
      - {level: 2, styles: [split], text: "Go to the piano and tell the time. Then go to the fruit bowl stand."}
      - {level: 3, styles: [casual_verb], text: "Head to the piano, tell the time, then head over to the fruit bowl stand."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the coffee table, look for Kenji, and answer a question."
    tasks: [["find_person_in_room", ["kenji", "coffee_table"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the coffee table, look for Kenji, who should be there, and answer a question."}
      - {level: 2, styles: [ellipsis], text: "Find Kenji at the coffee table and answer a question."}
      - {level: 3, styles: [question, casual_verb], text: "Can you head over to the coffee table, find Kenji and answer a question?"}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the hammer from the breakfast bar, put it on the fruit bowl stand, and find Tobias in the chopping block."
    tasks: [["update_object_location", ["hammer", "breakfast_bar"]], ["get_object", ["hammer", "breakfast_bar"]], ["put_object_in_location", ["fruit_bowl_stand", "hammer"]], ["find_person_in_room", ["tobias", "chopping_block"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please get the hammer from the breakfast bar and put it on the fruit bowl stand. Then find Tobias at the chopping block."}
      - {level: 2, styles: [casual_verb], text: "Move the hammer from the breakfast bar to the fruit bowl stand, and after that find Tobias at the chopping block."}
      - {level: 3, styles: [casual_verb], text: "Pick the hammer up off the breakfast bar, stick it on the fruit bowl stand, then go find Tobias at the chopping block."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say your team's affiliation, go to the pantry shelf, and navigate to the fruit bowl stand."
    tasks: [["wait_for_user_instruction", ["your_teams_affiliation"]], ["go_to_location", ["pantry_shelf"]], ["go_to_location", ["fruit_bowl_stand"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please state your team's affiliation, then proceed to the pantry shelf, and from there navigate to the fruit bowl stand."}
      - {level: 2, styles: [split, ellipsis], text: "Say your team's affiliation. Go to the pantry shelf, then to the fruit bowl stand."}
      - {level: 3, styles: [filler, casual_verb, ellipsis], text: "Just say your team's affiliation, then head to the pantry shelf and on to the fruit bowl stand."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "pick up the hammer from the console table, say the day of the month, and tell your team's name."
    tasks: [["update_object_location", ["hammer", "console_table"]], ["get_object", ["hammer", "console_table"]], ["wait_for_user_instruction", ["the_day_of_the_month"]], ["wait_for_user_instruction", ["your_teams_name"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "It would be great if you picked up the hammer from the console table; then say the day of the month and tell your team's name."}
      - {level: 2, styles: [question], text: "Can you pick up the hammer from the console table, say the day of the month, and tell your team's name?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Pick up the hammer off the console table, then tell me the day of the month and your team's name."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the spice rack, pick up the hammer from the coffee table, hand it to me, and answer a question."
    tasks: [["go_to_location", ["spice_rack"]], ["update_object_location", ["hammer", "coffee_table"]], ["get_object", ["hammer", "coffee_table"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["hammer", "current_loc"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please navigate to the spice rack first. Then pick up the hammer from the coffee table, hand it to me, and answer a question."}
      - {level: 2, styles: [punctuation], text: "Go to the spice rack, then pick up the hammer from the coffee table; hand it to me and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Head to the spice rack, grab the hammer off the coffee table, bring it to me, and answer a question."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell your team's country, find Oliver in the console table, and answer a question."
    tasks: [["wait_for_user_instruction", ["your_teams_country"]], ["find_person_in_room", ["oliver", "console_table"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please tell your team's country, then find Oliver, who is at the console table, and answer a question."}
      - {level: 2, styles: [split], text: "Tell your team's country. After that, find Oliver at the console table and answer a question."}
      - {level: 3, styles: [filler, casual_verb], text: "Okay, tell your team's country, then go find Oliver at the console table and answer a question."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp the lemonade from the piano, take the orange juice from the breakfast bar, and deliver it on the coffee table."
    tasks: [["update_object_location", ["lemonade", "piano"]], ["get_object", ["lemonade", "piano"]], ["update_object_location", ["orange_juice", "breakfast_bar"]], ["get_object", ["orange_juice", "breakfast_bar"]], ["put_object_in_location", ["coffee_table", "orange_juice"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly grasp the lemonade from the piano, and then take the orange juice that is on the breakfast bar and deliver it on the coffee table."}
      - {level: 2, styles: [split], text: "Grasp the lemonade from the piano. Then take the orange juice from the breakfast bar and put it on the coffee table."}
      - {level: 3, styles: [casual_verb], text: "Grab the lemonade off the piano, then take the orange juice from the breakfast bar over to the coffee table."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "pick up the orange juice from the window sill, deliver it on the changing table, and look for Pedro in the piano."
    tasks: [["update_object_location", ["orange_juice", "window_sill"]], ["get_object", ["orange_juice", "window_sill"]], ["put_object_in_location", ["changing_table", "orange_juice"]], ["find_person_in_room", ["pedro", "piano"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "Please pick up the orange juice from the window sill and deliver it on the changing table; thereafter, look for Pedro, who is at the piano."}
      - {level: 2, styles: [casual_verb], text: "Move the orange juice from the window sill to the changing table, then look for Pedro at the piano."}
      - {level: 3, styles: [split, contraction, punctuation], text: "Take the orange juice from the window sill and put it on the changing table. Then find Pedro — he's at the piano."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the screwdriver from the recycling bin, hand it to Kenji in the coffee table, and tell what day is today."
    tasks: [["update_object_location", ["screwdriver", "recycling_bin"]], ["get_object", ["screwdriver", "recycling_bin"]], ["find_person_in_room", ["kenji", "coffee_table"]], ["handover_object", ["screwdriver"]], ["wait_for_user_instruction", ["what_day_is_today"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "Please take the screwdriver from the recycling bin and hand it to Kenji, who is at the coffee table; then tell what day is today."}
      - {level: 2, styles: [split], text: "Take the screwdriver from the recycling bin and give it to Kenji at the coffee table. Then tell what day is today."}
      - {level: 3, styles: [casual_verb], text: "Pull the screwdriver out of the recycling bin, hand it to Kenji at the coffee table and tell what day is today."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say something about yourself, get the saucer from the breakfast bar, and say your team's country."
    tasks: [["wait_for_user_instruction", ["something_about_yourself"]], ["update_object_location", ["saucer", "breakfast_bar"]], ["get_object", ["saucer", "breakfast_bar"]], ["wait_for_user_instruction", ["your_teams_country"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "To start, please say something about yourself; next, get the saucer from the breakfast bar; finally, say your team's country."}
      - {level: 2, styles: [question], text: "Can you say something about yourself, get the saucer from the breakfast bar, and then say your team's country?"}
      - {level: 3, styles: [filler, casual_verb], text: "So, say something about yourself, grab the saucer off the breakfast bar, and say your team's country."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say a joke, say what day is tomorrow, and tell something about yourself."
    tasks: [["wait_for_user_instruction", ["a_joke"]], ["wait_for_user_instruction", ["what_day_is_tomorrow"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please begin by telling a joke, then say what day is tomorrow, and conclude by telling something about yourself."}
      - {level: 2, styles: [punctuation], text: "Say a joke; say what day is tomorrow; tell something about yourself."}
      - {level: 3, styles: [filler], text: "Okay, tell a joke, then say what day is tomorrow, and then say something about yourself."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "get the teddy bear from the piano, go to the breakfast bar, and give it to Grace."
    tasks: [["update_object_location", ["teddy_bear", "piano"]], ["get_object", ["teddy_bear", "piano"]], ["find_person_in_room", ["grace", "breakfast_bar"]], ["handover_object", ["teddy_bear"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please get the teddy bear from the piano, go to the breakfast bar, and give it to Grace, who will be waiting there."}
      - {level: 2, styles: [ellipsis], text: "Take the teddy bear from the piano to Grace at the breakfast bar."}
      - {level: 3, styles: [casual_verb], text: "Get the teddy bear off the piano, head to the breakfast bar and hand it to Grace."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell a joke, grasp the mineral water from the chopping block, bring it to Mary Ann in the coffee table, and answer a question."
    tasks: [["wait_for_user_instruction", ["a_joke"]], ["update_object_location", ["mineral_water", "chopping_block"]], ["get_object", ["mineral_water", "chopping_block"]], ["find_person_in_room", ["mary_ann", "coffee_table"]], ["handover_object", ["mineral_water"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please start by telling a joke. Then grasp the mineral water from the chopping block and bring it to Mary Ann at the coffee table, and finally answer a question."}
      - {level: 2, styles: [relative], text: "Tell a joke, take the mineral water from the chopping block, bring it to Mary Ann who is at the coffee table, and answer a question."}
      - {level: 3, styles: [casual_verb, contraction, punctuation], text: "Tell a joke, grab the mineral water off the chopping block, give it to Mary Ann — she's at the coffee table — and answer a question."}
  - grammar: 2016-cat1
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the screwdriver from the tool chest, place it on the counter, and navigate to the counter."
    tasks: [["update_object_location", ["screwdriver", "tool_chest"]], ["get_object", ["screwdriver", "tool_chest"]], ["put_object_in_location", ["counter", "screwdriver"]], ["go_to_location", ["counter"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly remove the screwdriver from the tool chest, set it on the counter, and afterwards navigate to the counter."}
      - {level: 2, styles: [pronoun], text: "Take the screwdriver from the tool chest, place it on the counter, then go there."}
      - {level: 3, styles: [casual_verb], text: "Take the screwdriver out of the tool chest, drop it on the counter and head to the counter."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "answer the quiz of the person raising their right arm in the gallery"
    structure: answerToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "gallery", "raising_right_arm"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the gallery, find the person who is raising their right arm, and answer the quiz they give you."}
      - {level: 2, styles: [reorder], text: "In the gallery, answer the quiz of the person raising their right arm."}
      - {level: 3, styles: [contraction, punctuation, pronoun], text: "There's a person raising their right arm in the gallery — answer their quiz."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "give me an orange juice from the breakfast bar"
    structure: bringMeObjFromPlcmt
    tasks: [["update_object_location", ["orange_juice", "breakfast_bar"]], ["get_object", ["orange_juice", "breakfast_bar"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["orange_juice", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to bring me an orange juice from the breakfast bar?"}
      - {level: 2, styles: [relative, contraction], text: "Get an orange juice that's on the breakfast bar and give it to me."}
      - {level: 3, styles: [casual_verb], text: "Grab me an orange juice off the breakfast bar."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me how many people in the laundry are wearing white jackets"
    structure: countClothPrsInRoom
    tasks: [["count_people", ["laundry", "white", "jacket"]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Could you please count the people in the laundry who are wearing white jackets and tell me how many there are?"}
      - {level: 2, styles: [reorder, question, split], text: "In the laundry, how many people are wearing white jackets? Tell me."}
      - {level: 3, styles: [question, reorder], text: "How many people are wearing white jackets in the laundry?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me how many cleaning supplies there are on the console table"
    structure: countObjOnPlcmt
    tasks: [["count_objects", ["cleaning", "console_table"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to count the cleaning supplies on the console table and report the number to me."}
      - {level: 2, styles: [casual_verb], text: "Count the cleaning supplies on the console table and tell me the total."}
      - {level: 3, styles: [question], text: "How many cleaning supplies are on the console table?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me how many persons pointing to the left are in the workshop"
    structure: countPrsInRoom
    tasks: [["count_people", ["workshop", "pointing_left"]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "Please determine how many persons in the workshop are pointing to the left, and let me know the number."}
      - {level: 2, styles: [relative], text: "Tell me the number of persons who are pointing to the left in the workshop."}
      - {level: 3, styles: [question], text: "How many people are pointing to the left in the workshop?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate a tape measure in the laundry then fetch it and bring it to me"
    structure: findObjInRoom+takeObj+deliverObjToMe
    tasks: [["update_object_location", ["tape_measure", "laundry"]], ["get_object", ["tape_measure", "laundry"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["tape_measure", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please locate a tape measure in the laundry. Once you have found it, fetch it and bring it to me."}
      - {level: 2, styles: [question, ellipsis], text: "Can you find a tape measure in the laundry and bring it to me?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab me a tape measure from the laundry."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate a tool in the nursery then take it and bring it to the person raising their right arm in the gallery"
    structure: findObjInRoom+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["tools", "nursery"]], ["get_object", ["tools", "nursery"]], ["find_person_in_room", ["man", "gallery", "raising_right_arm"]], ["handover_object", ["tools"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Your job is to locate a tool in the nursery, take it, and bring it to the person in the gallery who is raising their right arm."}
      - {level: 2, styles: [split], text: "Find a tool in the nursery and pick it up. Then bring it to the person raising their right arm in the gallery."}
      - {level: 3, styles: [casual_verb], text: "Snag a tool from the nursery and take it to the person raising their right arm in the gallery."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a beverage in the laundry then take it and throw it in the trash"
    structure: findObjInRoom+takeObj+putObjInTrash
    tasks: [["update_object_location", ["beverages", "laundry"]], ["get_object", ["beverages", "laundry"]], ["put_object_in_location", ["recycling_bin", "beverages"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly find a beverage in the laundry, then take it and dispose of it in the trash."}
      - {level: 2, styles: [relative, casual_verb], text: "Pick up a beverage you find in the laundry and throw it in the trash."}
      - {level: 3, styles: [filler, casual_verb, ellipsis], text: "Just toss a beverage from the laundry in the trash."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate a scrub brush in the scullery then take it and deliver it to mary ann in the gallery"
    structure: findObjInRoom+takeObj+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["scrub_brush", "scullery"]], ["get_object", ["scrub_brush", "scullery"]], ["find_person_in_room", ["mary_ann", "gallery"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to locate a scrub brush in the scullery, take it, and deliver it to Mary Ann, who is in the gallery."}
      - {level: 2, styles: [reorder, pronoun], text: "Mary Ann in the gallery needs a scrub brush; find one in the scullery, take it and deliver it to her."}
      - {level: 3, styles: [casual_verb], text: "Fetch a scrub brush from the scullery and give it to Mary Ann in the gallery."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "locate a person pointing to the left in the laundry and answer a question"
    structure: findPrsInRoom+answerQuestion
    tasks: [["find_person_in_room", ["man", "laundry", "pointing_left"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please locate a person who is pointing to the left in the laundry and answer a question they have."}
      - {level: 2, styles: [reorder], text: "In the laundry, find a person pointing to the left and answer a question."}
      - {level: 3, styles: [contraction, split], text: "There's a person pointing to the left in the laundry. Answer a question for them."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "find a person raising their left arm in the gallery and follow them to the piano"
    structure: findPrsInRoom+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "gallery", "raising_left_arm"]], ["follow_person", ["man", "piano"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, question], text: "Would you please find a person in the gallery who is raising their left arm and follow them to the piano?"}
      - {level: 2, styles: [split], text: "Find a person raising their left arm in the gallery. Follow them to the piano."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Spot a person raising their left arm in the gallery and tag along to the piano."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "look for a lying person in the scullery and escort them to the changing table"
    structure: findPrsInRoom+guidePrsToBeacon
    tasks: [["find_person_in_room", ["man", "scullery", "lying"]], ["guide_person", ["man", "changing_table"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "You are asked to look for a person who is lying in the scullery and escort them to the changing table."}
      - {level: 2, styles: [reorder, casual_verb], text: "In the scullery, look for a lying person and take them to the changing table."}
      - {level: 3, styles: [casual_verb, contraction], text: "Find the lying person in the scullery and walk 'em over to the changing table."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "follow tobias from the recycling bin to the sun lounge"
    structure: followNameFromBeacToRoom
    tasks: [["find_person_in_room", ["tobias", "recycling_bin"]], ["follow_person", ["tobias", "sun_lounge"]]]
    rewordings:
      - {level: 1, styles: [polite, split, relative, pronoun], text: "Please go to the recycling bin, where you will find Tobias. Follow him from there to the sun lounge."}
      - {level: 2, styles: [reorder], text: "From the recycling bin, follow Tobias to the sun lounge."}
      - {level: 3, styles: [casual_verb], text: "Tail Tobias from the recycling bin to the sun lounge."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "follow the person pointing to the right at the coffee table"
    structure: followPrsAtLoc
    tasks: [["find_person_in_room", ["man", "coffee_table", "pointing_right"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please follow the person who is pointing to the right at the coffee table."}
      - {level: 2, styles: [split, pronoun], text: "There is a person at the coffee table pointing to the right. Follow them."}
      - {level: 3, styles: [filler, casual_verb], text: "Um, go after the person pointing to the right at the coffee table."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the pantry shelf then locate a mineral water and grasp it and deliver it to grace in the laundry"
    structure: goToLoc+findObj+takeObj+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["mineral_water", "pantry_shelf"]], ["get_object", ["mineral_water", "pantry_shelf"]], ["find_person_in_room", ["grace", "laundry"]], ["handover_object", ["mineral_water"]]]
    rewordings:
      - {level: 1, styles: [polite, split, pronoun], text: "Please navigate to the pantry shelf and locate a mineral water there. Grasp it, and then deliver it to Grace in the laundry."}
      - {level: 2, styles: [relative, contraction], text: "Go to the pantry shelf, find a mineral water, pick it up and deliver it to Grace, who's in the laundry."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab a mineral water from the pantry shelf and bring it to Grace in the laundry."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the nursery then locate a toy and take it and put it on the changing table"
    structure: goToLoc+findObj+takeObj+placeObjOnPlcmt
    tasks: [["update_object_location", ["toys", "nursery"]], ["get_object", ["toys", "nursery"]], ["put_object_in_location", ["changing_table", "toys"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly navigate to the nursery, locate a toy, take it, and then put it on the changing table."}
      - {level: 2, styles: [reorder, ellipsis], text: "In the nursery, find a toy and put it on the changing table."}
      - {level: 3, styles: [question, casual_verb], text: "Can you grab a toy from the nursery and stick it on the changing table?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the piano then look for a teddy bear and fetch it and deliver it to the person raising their right arm in the sun lounge"
    structure: goToLoc+findObj+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["teddy_bear", "piano"]], ["get_object", ["teddy_bear", "piano"]], ["find_person_in_room", ["man", "sun_lounge", "raising_right_arm"]], ["handover_object", ["teddy_bear"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "It would be great if you went to the piano, looked for a teddy bear there, fetched it, and delivered it to the person in the sun lounge who is raising their right arm."}
      - {level: 2, styles: [split], text: "Go to the piano and look for a teddy bear. Fetch it and deliver it to the person raising their right arm in the sun lounge."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "Take a teddy bear from the piano to the person raising their right arm in the sun lounge."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "go to the chopping block then locate the standing person and follow them"
    structure: goToLoc+findPrs+followPrs
    tasks: [["find_person_in_room", ["man", "chopping_block", "standing"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please go to the chopping block, locate the person who is standing there, and follow them."}
      - {level: 2, styles: [reorder], text: "At the chopping block, find the standing person and follow them."}
      - {level: 3, styles: [casual_verb, contraction], text: "Head to the chopping block, find the standing person and follow 'em."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the tool chest then locate the waving person and tell your teams country"
    structure: goToLoc+findPrs+talkInfo
    tasks: [["find_person_in_room", ["man", "tool_chest", "waving"]], ["wait_for_user_instruction", ["your_teams_country"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please navigate to the tool chest. There, locate the waving person and tell them your teams country."}
      - {level: 2, styles: [reorder, ellipsis], text: "Tell your teams country to the waving person at the tool chest."}
      - {level: 3, styles: [filler, casual_verb], text: "Okay, head over to the tool chest, find the waving person and say your teams country."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the breakfast bar then locate the person raising their right arm and take them to the crib"
    structure: goToLoc+findPrs+guidePrsToBeacon
    tasks: [["find_person_in_room", ["man", "breakfast_bar", "raising_right_arm"]], ["guide_person", ["man", "crib"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I need you to make your way to the breakfast bar, locate the person who is raising their right arm, and take them to the crib."}
      - {level: 2, styles: [question], text: "Could you go to the breakfast bar, find the person raising their right arm, and take them to the crib?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Walk the person raising their right arm at the breakfast bar over to the crib."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the wash basin then meet grace and answer a quiz"
    structure: goToLoc+meetName+answerQuestion
    tasks: [["meet_person", ["grace", "wash_basin"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, split, relative], text: "Please navigate to the wash basin, where you will meet Grace. Then answer a quiz."}
      - {level: 2, styles: [ellipsis], text: "Meet Grace at the wash basin and answer a quiz."}
      - {level: 3, styles: [casual_verb, contraction, relative], text: "Head to the wash basin, meet Grace, and answer a quiz she's got for you."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "navigate to the workbench then meet kenji and follow them to the spice rack"
    structure: goToLoc+meetName+followPrsToRoom
    tasks: [["meet_person", ["kenji", "workbench"]], ["follow_person", ["kenji", "spice_rack"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Kindly proceed to the workbench, meet Kenji there, and subsequently follow him to the spice rack."}
      - {level: 2, styles: [split], text: "Go to the workbench and meet Kenji. Follow Kenji to the spice rack."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Meet Kenji at the workbench and tag along to the spice rack."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say hello to the person wearing a red t shirt in the workshop and tell what day is today"
    structure: greetClothDscInRm+talkInfo
    tasks: [["find_person_in_room", ["man", "workshop", "red", "t_shirt"]], ["greet_person", ["man"]], ["wait_for_user_instruction", ["what_day_is_today"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please greet the person in the workshop who is wearing a red t shirt and inform them what day is today."}
      - {level: 2, styles: [reorder], text: "In the workshop, say hello to the person wearing a red t shirt and tell what day is today."}
      - {level: 3, styles: [casual_verb, contraction, described], text: "Say hi to the person in the red t shirt in the workshop and tell 'em what day is today."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "introduce yourself to the person wearing an orange blouse in the nursery and take them to the tool chest"
    structure: greetClothDscInRm+guidePrsToBeacon
    tasks: [["find_person_in_room", ["man", "nursery", "orange", "blouse"]], ["greet_person", ["man"]], ["guide_person", ["man", "tool_chest"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you introduce yourself to the person who is wearing an orange blouse in the nursery, and afterwards take them to the tool chest?"}
      - {level: 2, styles: [split], text: "Find the person wearing an orange blouse in the nursery. Introduce yourself and take them to the tool chest."}
      - {level: 3, styles: [described, casual_verb], text: "Introduce yourself to the person in the orange blouse in the nursery and walk them to the tool chest."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "greet the person wearing a red shirt in the gallery and answer a question"
    structure: greetClothDscInRm+answerQuestion
    tasks: [["find_person_in_room", ["man", "gallery", "red", "shirt"]], ["greet_person", ["man"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you kindly greet the person wearing a red shirt in the gallery and answer a question from them?"}
      - {level: 2, styles: [reorder], text: "In the gallery, greet the person wearing a red shirt, then answer a question."}
      - {level: 3, styles: [casual_verb, described], text: "Say hi to the person in the red shirt in the gallery and answer a question."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "salute zoe in the scullery and follow them"
    structure: greetNameInRm+followPrs
    tasks: [["find_person_in_room", ["zoe", "scullery"]], ["greet_person", ["zoe"]], ["follow_person", ["zoe"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please salute Zoe, who is in the scullery, and then follow her."}
      - {level: 2, styles: [punctuation], text: "Greet Zoe in the scullery, then follow her."}
      - {level: 3, styles: [casual_verb], text: "Say hi to Zoe in the scullery and follow her wherever she goes."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "greet hugo in the sun lounge and lead them to the chopping block"
    structure: greetNameInRm+guidePrsToBeacon
    tasks: [["find_person_in_room", ["hugo", "sun_lounge"]], ["greet_person", ["hugo"]], ["guide_person", ["hugo", "chopping_block"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please go to the sun lounge and greet Hugo. Afterwards, lead him to the chopping block."}
      - {level: 2, styles: [question], text: "Could you greet Hugo in the sun lounge and guide him to the chopping block?"}
      - {level: 3, styles: [casual_verb], text: "Say hello to Hugo in the sun lounge, then walk him over to the chopping block."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "introduce yourself to mary ann in the nursery and say something about yourself"
    structure: greetNameInRm+talkInfo
    tasks: [["find_person_in_room", ["mary_ann", "nursery"]], ["greet_person", ["mary_ann"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "You should introduce yourself to Mary Ann, who is in the nursery, and then say something about yourself."}
      - {level: 2, styles: [split], text: "Go to Mary Ann in the nursery. Introduce yourself and say something about yourself."}
      - {level: 3, styles: [casual_verb], text: "Introduce yourself to Mary Ann in the nursery and tell her something about yourself."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take the person wearing a blue jacket from the crib to the laundry"
    structure: guideClothPrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "crib", "blue", "jacket"]], ["guide_person", ["man", "laundry"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please escort the person who is wearing a blue jacket from the crib to the laundry."}
      - {level: 2, styles: [split, contraction, pronoun], text: "There's a person wearing a blue jacket at the crib. Take them to the laundry."}
      - {level: 3, styles: [casual_verb, described], text: "Walk the person in the blue jacket from the crib over to the laundry."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "escort tobias from the breakfast bar to the fruit bowl stand"
    structure: guideNameFromBeacToBeac
    tasks: [["find_person_in_room", ["tobias", "breakfast_bar"]], ["guide_person", ["tobias", "fruit_bowl_stand"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please go to the breakfast bar and find Tobias. Then escort him to the fruit bowl stand."}
      - {level: 2, styles: [reorder], text: "From the breakfast bar, guide Tobias to the fruit bowl stand."}
      - {level: 3, styles: [question, casual_verb], text: "Can you walk Tobias from the breakfast bar to the fruit bowl stand?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "lead the waving person from the wash basin to the workbench"
    structure: guidePrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "wash_basin", "waving"]], ["guide_person", ["man", "workbench"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly lead the person who is waving, located at the wash basin, to the workbench."}
      - {level: 2, styles: [split], text: "Find the waving person at the wash basin. Lead them to the workbench."}
      - {level: 3, styles: [casual_verb], text: "Take the waving person from the wash basin over to the workbench."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "meet kenji at the breakfast bar then locate them in the workshop"
    structure: meetNameAtLocThenFindInRm
    tasks: [["meet_person", ["kenji", "breakfast_bar"]], ["find_person_in_room", ["kenji", "workshop"]]]
    rewordings:
      - {level: 1, styles: [polite, split, pronoun], text: "Please meet Kenji at the breakfast bar. Afterwards, locate him in the workshop."}
      - {level: 2, styles: [reorder, pronoun], text: "After meeting Kenji at the breakfast bar, find him in the workshop."}
      - {level: 3, styles: [casual_verb], text: "Meet Kenji at the breakfast bar, then go find him in the workshop."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "meet zoe in the sun lounge and say the day of the week"
    structure: meetPrsAtBeac+talkInfo
    tasks: [["meet_person", ["zoe", "sun_lounge"]], ["wait_for_user_instruction", ["the_day_of_the_week"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please meet Zoe in the sun lounge and tell her the day of the week?"}
      - {level: 2, styles: [split], text: "Meet Zoe in the sun lounge. Tell her the day of the week."}
      - {level: 3, styles: [filler], text: "Just go meet Zoe in the sun lounge and tell her the day of the week."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "meet pedro in the laundry and follow them to the breakfast bar"
    structure: meetPrsAtBeac+followPrsToRoom
    tasks: [["meet_person", ["pedro", "laundry"]], ["follow_person", ["pedro", "breakfast_bar"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to meet Pedro, who is in the laundry, and follow him to the breakfast bar."}
      - {level: 2, styles: [contraction], text: "Once you've met Pedro in the laundry, follow him to the breakfast bar."}
      - {level: 3, styles: [casual_verb], text: "Meet Pedro in the laundry and tail him to the breakfast bar."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "meet grace in the nursery and guide them to the spice rack"
    structure: meetPrsAtBeac+guidePrsToBeacon
    tasks: [["meet_person", ["grace", "nursery"]], ["guide_person", ["grace", "spice_rack"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please go to the nursery and meet Grace. Then guide her to the spice rack."}
      - {level: 2, styles: [question, casual_verb], text: "Can you meet Grace in the nursery and take her to the spice rack?"}
      - {level: 3, styles: [casual_verb], text: "Meet Grace in the nursery and show her the way to the spice rack."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "fetch a mug from the changing table and deliver it to me"
    structure: takeObjFromPlcmt+deliverObjToMe
    tasks: [["update_object_location", ["mug", "changing_table"]], ["get_object", ["mug", "changing_table"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["mug", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly fetch a mug from the changing table and deliver it to me?"}
      - {level: 2, styles: [relative, contraction], text: "Bring me a mug that's on the changing table."}
      - {level: 3, styles: [casual_verb], text: "Grab me a mug off the changing table."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take a hammer from the counter and give it to ingrid in the workshop"
    structure: takeObjFromPlcmt+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["hammer", "counter"]], ["get_object", ["hammer", "counter"]], ["find_person_in_room", ["ingrid", "workshop"]], ["handover_object", ["hammer"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take a hammer from the counter and give it to Ingrid, who is in the workshop."}
      - {level: 2, styles: [reorder], text: "Give Ingrid in the workshop a hammer from the counter."}
      - {level: 3, styles: [casual_verb, contraction, punctuation], text: "Grab a hammer off the counter and hand it to Ingrid — she's in the workshop."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take a scrub brush from the chopping block and place it on the window sill"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [["update_object_location", ["scrub_brush", "chopping_block"]], ["get_object", ["scrub_brush", "chopping_block"]], ["put_object_in_location", ["window_sill", "scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly take a scrub brush from the chopping block and place it on the window sill."}
      - {level: 2, styles: [question, casual_verb], text: "Could you move a scrub brush from the chopping block to the window sill?"}
      - {level: 3, styles: [ellipsis, polite], text: "Scrub brush from the chopping block onto the window sill, please."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "take a cleaning supply from the changing table and throw it in the trash"
    structure: takeObjFromPlcmt+putObjInTrash
    tasks: [["update_object_location", ["cleaning", "changing_table"]], ["get_object", ["cleaning", "changing_table"]], ["put_object_in_location", ["recycling_bin", "cleaning"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take a cleaning supply that is on the changing table and throw it in the trash."}
      - {level: 2, styles: [split], text: "Take a cleaning supply from the changing table. Throw it in the trash."}
      - {level: 3, styles: [casual_verb], text: "Toss a cleaning supply from the changing table in the trash."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "grasp a beverage from the fruit bowl stand and give it to the person raising their right arm in the laundry"
    structure: takeObjFromPlcmt+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["beverages", "fruit_bowl_stand"]], ["get_object", ["beverages", "fruit_bowl_stand"]], ["find_person_in_room", ["man", "laundry", "raising_right_arm"]], ["handover_object", ["beverages"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "I need you to grasp a beverage from the fruit bowl stand and give it to the person in the laundry who is raising their right arm."}
      - {level: 2, styles: [ellipsis], text: "Give a beverage from the fruit bowl stand to the person raising their right arm in the laundry."}
      - {level: 3, styles: [casual_verb], text: "Pick up a beverage at the fruit bowl stand and hand it to the person raising their right arm in the laundry."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "say your teams affiliation to the person raising their left arm in the scullery"
    structure: talkInfoToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "scullery", "raising_left_arm"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, reorder], text: "Please find the person who is raising their left arm in the scullery and say your teams affiliation to them."}
      - {level: 2, styles: [reorder], text: "To the person raising their left arm in the scullery, say your teams affiliation."}
      - {level: 3, styles: [casual_verb, reorder], text: "Tell the person raising their left arm in the scullery your teams affiliation."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me what is the lightest tableware on the piano"
    structure: tellCatPropOnPlcmt
    tasks: [["tell_extreme_object", ["lightest", "piano", "tableware"]]]
    rewordings:
      - {level: 1, styles: [polite, question, reorder], text: "Could you please tell me which tableware on the piano is the lightest?"}
      - {level: 2, styles: [relative], text: "Tell me the lightest tableware that is on the piano."}
      - {level: 3, styles: [question, contraction], text: "What's the lightest tableware on the piano?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me what is the heaviest object on the breakfast bar"
    structure: tellObjPropOnPlcmt
    tasks: [["tell_extreme_object", ["heaviest", "breakfast_bar"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "I would like you to identify the heaviest object on the breakfast bar and tell me what it is."}
      - {level: 2, styles: [question, reorder], text: "Which object on the breakfast bar is the heaviest?"}
      - {level: 3, styles: [question, contraction], text: "What's the heaviest object on the breakfast bar?"}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell the gesture of the person at the fruit bowl stand to the person at the coffee table"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [["tell_person_info", ["gesture", "fruit_bowl_stand", "coffee_table"]]]
    rewordings:
      - {level: 1, styles: [polite, split, pronoun], text: "Please observe the gesture of the person at the fruit bowl stand. Then tell it to the person at the coffee table."}
      - {level: 2, styles: [reorder], text: "Tell the person at the coffee table the gesture of the person at the fruit bowl stand."}
      - {level: 3, styles: [casual_verb, reorder, contraction], text: "Let the person at the coffee table know what gesture the person at the fruit bowl stand's making."}
  - grammar: gpsr2024
    arena: tests/interpretation/arena_lakeside.yaml
    original: "tell me the pose of the person in the gallery"
    structure: tellPrsInfoInLoc
    tasks: [["tell_person_info", ["pose", "gallery"]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Could you please tell me the pose of the person who is in the gallery?"}
      - {level: 2, styles: [casual_verb, pronoun], text: "Check the pose of the person in the gallery and report it to me."}
      - {level: 3, styles: [question, contraction], text: "What's the pose of the person in the gallery?"}
