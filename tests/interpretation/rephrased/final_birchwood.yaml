# Held-out set: rewordings, at the three levels of the 2026 rule, of generated commands (the
# thesis grammar, 2016 Category I, the 2024-2026 set) in the evaluation's unseen arena, drawn
# with seeds no other set uses, with the task list of the command each rewords.
#
# Each original was generated for the Birchwood Cottage arena (thesis seed 61, 2016 Category I
# seed 62, 2024-2026 set seed 63). Every original has three paraphrases in the style of the
# 2026 GPSR rule: level 1 the most complex or formal, level 2 plainer, level 3 short and
# natural. Objects, categories, placements, rooms, beacons, names, gestures, poses, clothes
# and the things to say are kept as in the original; the task list is the generated one and
# stays the right answer for every rewording. Styles name the devices each rewording uses.
items:
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "reach the kitchen and find the lemon"
    tasks: [["update_object_location", ["lemon", "kitchen"]], ["get_object", ["lemon", "kitchen"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please proceed to the kitchen and locate the lemon there."}
      - {level: 2, styles: [reorder, contraction], text: "Find the lemon once you've reached the kitchen."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, head to the kitchen and find the lemon."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get into the living room, find a person and follow her"
    tasks: [["update_object_location", ["man", "living_room"]], ["get_object", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please enter the living room, locate a person, and follow her."}
      - {level: 2, styles: [split], text: "Go into the living room and find a person. Then follow her."}
      - {level: 3, styles: [casual_verb], text: "Pop into the living room, find a person and follow her."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the detergent from the writing desk and deliver it to Nora in the kitchen"
    tasks: [["update_object_location", ["detergent", "writing_desk"]], ["get_object", ["detergent", "writing_desk"]], ["find_person_in_room", ["nora", "kitchen"]], ["handover_object", ["detergent"]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Could you please take the detergent from the writing desk and deliver it to Nora, who is in the kitchen?"}
      - {level: 2, styles: [reorder], text: "From the writing desk, take the detergent and bring it to Nora in the kitchen."}
      - {level: 3, styles: [casual_verb], text: "Grab the detergent from the writing desk and give it to Nora in the kitchen."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for the calling person in the bedroom and follow her to the kitchen"
    tasks: [["update_object_location", ["man_call", "bedroom"]], ["get_object", ["man_call", "kitchen"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please search the bedroom for the person who is calling, and follow her to the kitchen."}
      - {level: 2, styles: [reorder], text: "In the bedroom, look for the calling person and follow her to the kitchen."}
      - {level: 3, styles: [punctuation], text: "Find the calling person in the bedroom, then follow her to the kitchen."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a person in the living room and answer a question"
    tasks: [["find_person_in_room", ["living_room"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please locate a person in the living room and answer a question?"}
      - {level: 2, styles: [reorder], text: "In the living room, find a person and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Go find a person in the living room and answer a question."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the detergent from the writing desk and carry it to the pantry"
    tasks: [["update_object_location", ["detergent", "writing_desk"]], ["get_object", ["detergent", "writing_desk"]], ["put_object_in_location", ["pantry", "detergent"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please retrieve the detergent that is on the writing desk and carry it to the pantry."}
      - {level: 2, styles: [ellipsis], text: "Take the detergent from the writing desk to the pantry."}
      - {level: 3, styles: [casual_verb], text: "Grab the detergent off the writing desk and bring it to the pantry."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get into the living room and look for the cereal bowl"
    tasks: [["update_object_location", ["cereal_bowl", "living_room"]], ["get_object", ["cereal_bowl", "living_room"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly enter the living room and search for the cereal bowl."}
      - {level: 2, styles: [split], text: "Go into the living room. Look for the cereal bowl there."}
      - {level: 3, styles: [casual_verb], text: "Head into the living room and look for the cereal bowl."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the study and find the iced tea"
    tasks: [["update_object_location", ["iced_tea", "study"]], ["get_object", ["iced_tea", "study"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you go to the study and locate the iced tea, please?"}
      - {level: 2, styles: [casual_verb], text: "Head over to the study and find the iced tea."}
      - {level: 3, styles: [filler], text: "Hey, go to the study and find the iced tea."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the lemon from the dresser and take it to the display cabinet"
    tasks: [["update_object_location", ["lemon", "dresser"]], ["get_object", ["lemon", "dresser"]], ["put_object_in_location", ["display_cabinet", "lemon"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please pick up the lemon that is on the dresser and take it to the display cabinet."}
      - {level: 2, styles: [ellipsis], text: "Take the lemon from the dresser over to the display cabinet."}
      - {level: 3, styles: [casual_verb], text: "Grab the lemon from the dresser and put it on the display cabinet."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "reach the kitchen, find a person and follow her to the study"
    tasks: [["update_object_location", ["man", "kitchen"]], ["get_object", ["man", "study"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please go to the kitchen, locate a person, and follow her to the study."}
      - {level: 2, styles: [split], text: "Go to the kitchen and find a person. Follow her to the study."}
      - {level: 3, styles: [casual_verb], text: "Head to the kitchen, find a person and follow her to the study."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a person in the living room and tell your name"
    tasks: [["find_person_in_room", ["living_room"]], ["wait_for_user_instruction", ["your_name"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please find a person in the living room and tell them your name?"}
      - {level: 2, styles: [reorder], text: "In the living room, find a person and tell your name."}
      - {level: 3, styles: [casual_verb], text: "Go find a person in the living room and say your name."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get into the study, look for a person and say the date"
    tasks: [["find_person_in_room", ["study"]], ["wait_for_user_instruction", ["the_date"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please enter the study, look for a person, and tell them the date."}
      - {level: 2, styles: [split], text: "Go into the study and look for a person. Then say the date."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Head into the study, find a person, say the date."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the lemon from the dresser and carry it to me"
    tasks: [["update_object_location", ["lemon", "dresser"]], ["get_object", ["lemon", "dresser"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["lemon", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly take the lemon from the dresser and carry it over to me?"}
      - {level: 2, styles: [relative, contraction], text: "Bring me the lemon that's on the dresser."}
      - {level: 3, styles: [casual_verb], text: "Grab the lemon from the dresser and bring it to me."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the hallway and find the iced tea"
    tasks: [["update_object_location", ["iced_tea", "hallway"]], ["get_object", ["iced_tea", "hallway"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the hallway and locate the iced tea."}
      - {level: 2, styles: [reorder], text: "Find the iced tea after going to the hallway."}
      - {level: 3, styles: [casual_verb, filler], text: "Just head to the hallway and find the iced tea."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the marker from the counter and carry it to Sara which is in the kitchen"
    tasks: [["update_object_location", ["marker", "counter"]], ["get_object", ["marker", "counter"]], ["find_person_in_room", ["sara", "kitchen"]], ["handover_object", ["marker"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the marker from the counter and carry it to Sara, who is in the kitchen."}
      - {level: 2, styles: [reorder, punctuation, pronoun], text: "Sara is in the kitchen; take the marker from the counter and bring it to her."}
      - {level: 3, styles: [casual_verb], text: "Grab the marker from the counter and give it to Sara in the kitchen."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the living room and say the date"
    tasks: [["find_person_in_room", ["man_call", "living_room"]], ["wait_for_user_instruction", ["the_date"]]]
    rewordings:
      - {level: 1, styles: [polite, described], text: "Please find the person who is calling in the living room and tell them the date."}
      - {level: 2, styles: [pronoun], text: "Find the calling person in the living room and tell them the date."}
      - {level: 3, styles: [reorder], text: "In the living room, find the calling person and say the date."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the cereal bowl from the counter and carry it to Felix at the kitchen"
    tasks: [["update_object_location", ["cereal_bowl", "counter"]], ["get_object", ["cereal_bowl", "counter"]], ["find_person_in_room", ["felix", "kitchen"]], ["handover_object", ["cereal_bowl"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you take the cereal bowl from the counter and carry it to Felix in the kitchen, please?"}
      - {level: 2, styles: [split], text: "Take the cereal bowl from the counter. Then bring it to Felix at the kitchen."}
      - {level: 3, styles: [casual_verb], text: "Grab the cereal bowl off the counter and take it to Felix in the kitchen."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get into the hallway, find a person and speak the time"
    tasks: [["find_person_in_room", ["hallway"]], ["wait_for_user_instruction", ["the_time"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please enter the hallway, find a person, and tell them the time."}
      - {level: 2, styles: [reorder, ellipsis], text: "Find a person in the hallway and tell them the time."}
      - {level: 3, styles: [casual_verb], text: "Head into the hallway, find a person, and say the time."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the hallway and speak what time is it"
    tasks: [["find_person_in_room", ["man_call", "hallway"]], ["wait_for_user_instruction", ["what_time_is_it"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please locate the calling person in the hallway and tell them what time is it?"}
      - {level: 2, styles: [reorder], text: "In the hallway, find the calling person and say what time is it."}
      - {level: 3, styles: [punctuation], text: "Find the calling person in the hallway, then tell what time is it."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the peach from the display cabinet and bring it to the breakfast table"
    tasks: [["update_object_location", ["peach", "display_cabinet"]], ["get_object", ["peach", "display_cabinet"]], ["put_object_in_location", ["breakfast_table", "peach"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please get the peach that is on the display cabinet and bring it to the breakfast table."}
      - {level: 2, styles: [ellipsis, casual_verb], text: "Move the peach from the display cabinet to the breakfast table."}
      - {level: 3, styles: [casual_verb], text: "Grab the peach from the display cabinet and put it on the breakfast table."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the cereal bowl from the coffee table and deliver it to Victor which is in the hallway"
    tasks: [["update_object_location", ["cereal_bowl", "coffee_table"]], ["get_object", ["cereal_bowl", "coffee_table"]], ["find_person_in_room", ["victor", "hallway"]], ["handover_object", ["cereal_bowl"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly grasp the cereal bowl from the coffee table and deliver it to Victor, who is in the hallway."}
      - {level: 2, styles: [reorder, split, pronoun], text: "Victor is in the hallway. Pick up the cereal bowl from the coffee table and deliver it to him."}
      - {level: 3, styles: [casual_verb], text: "Grab the cereal bowl off the coffee table and give it to Victor in the hallway."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the living room, look for a person and say what time is it"
    tasks: [["find_person_in_room", ["living_room"]], ["wait_for_user_instruction", ["what_time_is_it"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the living room, look for a person there, and say what time is it."}
      - {level: 2, styles: [split, pronoun], text: "Go to the living room and look for a person. Tell them what time is it."}
      - {level: 3, styles: [casual_verb], text: "Head to the living room, find a person and say what time is it."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the hallway and say the day of the month"
    tasks: [["find_person_in_room", ["man_call", "hallway"]], ["wait_for_user_instruction", ["the_day_of_the_month"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please find the calling person in the hallway and tell them the day of the month?"}
      - {level: 2, styles: [described, relative], text: "Find the person who is calling in the hallway and say the day of the month."}
      - {level: 3, styles: [reorder], text: "In the hallway, find the calling person and say the day of the month."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a person in the hallway and follow her to the living room"
    tasks: [["update_object_location", ["man", "hallway"]], ["get_object", ["man", "living_room"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please locate a person in the hallway and follow her to the living room."}
      - {level: 2, styles: [split], text: "Find a person in the hallway. Follow her to the living room."}
      - {level: 3, styles: [reorder], text: "In the hallway, find a person and follow her to the living room."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the popcorn from the storage chest and deliver it to the dresser"
    tasks: [["update_object_location", ["popcorn", "storage_chest"]], ["get_object", ["popcorn", "storage_chest"]], ["put_object_in_location", ["dresser", "popcorn"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please get the popcorn from the storage chest and deliver it to the dresser?"}
      - {level: 2, styles: [ellipsis], text: "Take the popcorn from the storage chest to the dresser."}
      - {level: 3, styles: [casual_verb], text: "Grab the popcorn from the storage chest and put it on the dresser."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get into the living room, look for a person and speak the day of the week"
    tasks: [["find_person_in_room", ["living_room"]], ["wait_for_user_instruction", ["the_day_of_the_week"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go into the living room, look for a person, and tell them the day of the week."}
      - {level: 2, styles: [reorder], text: "Look for a person in the living room and tell them the day of the week."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Head into the living room, find a person, say the day of the week."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the peach from the bookshelf and carry it to me"
    tasks: [["update_object_location", ["peach", "bookshelf"]], ["get_object", ["peach", "bookshelf"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["peach", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you kindly get the peach from the bookshelf and carry it to me?"}
      - {level: 2, styles: [relative, contraction], text: "Bring me the peach that's on the bookshelf."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab me the peach from the bookshelf."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the bedroom and tell the name of your team"
    tasks: [["find_person_in_room", ["man_call", "bedroom"]], ["wait_for_user_instruction", ["the_name_of_your_team"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please find the calling person in the bedroom and tell them the name of your team."}
      - {level: 2, styles: [reorder], text: "In the bedroom, find the calling person and tell the name of your team."}
      - {level: 3, styles: [casual_verb], text: "Go find the calling person in the bedroom and say the name of your team."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the hallway, find a person and follow her"
    tasks: [["update_object_location", ["man", "hallway"]], ["get_object", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you navigate to the hallway, find a person there, and follow her?"}
      - {level: 2, styles: [reorder, contraction], text: "Once you're in the hallway, find a person and follow her."}
      - {level: 3, styles: [casual_verb], text: "Head to the hallway, find a person and follow her."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "find the calling person in the kitchen and follow her"
    tasks: [["update_object_location", ["man_call", "kitchen"]], ["get_object", ["man_call"]]]
    rewordings:
      - {level: 1, styles: [polite, described], text: "Please locate the person who is calling in the kitchen and follow her."}
      - {level: 2, styles: [punctuation], text: "Find the calling person in the kitchen, then follow her."}
      - {level: 3, styles: [reorder, filler], text: "Okay, in the kitchen, find the calling person and follow her."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the iced tea from the coffee table and take it to me"
    tasks: [["update_object_location", ["iced_tea", "coffee_table"]], ["get_object", ["iced_tea", "coffee_table"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["iced_tea", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please pick up the iced tea from the coffee table and bring it to me?"}
      - {level: 2, styles: [relative], text: "Bring me the iced tea that is on the coffee table."}
      - {level: 3, styles: [casual_verb], text: "Grab the iced tea off the coffee table and bring it to me."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the cereal bowl from the side table and take it to Felix in the hallway"
    tasks: [["update_object_location", ["cereal_bowl", "side_table"]], ["get_object", ["cereal_bowl", "side_table"]], ["find_person_in_room", ["felix", "hallway"]], ["handover_object", ["cereal_bowl"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please pick up the cereal bowl from the side table and take it to Felix, who is in the hallway."}
      - {level: 2, styles: [ellipsis], text: "Take the cereal bowl from the side table to Felix in the hallway."}
      - {level: 3, styles: [casual_verb], text: "Grab the cereal bowl from the side table and hand it to Felix in the hallway."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a person in the bedroom and say the day of the month"
    tasks: [["find_person_in_room", ["bedroom"]], ["wait_for_user_instruction", ["the_day_of_the_month"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please look for a person in the bedroom and tell them the day of the month?"}
      - {level: 2, styles: [split], text: "Look for a person in the bedroom. Then tell them the day of the month."}
      - {level: 3, styles: [reorder], text: "In the bedroom, find a person and say the day of the month."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the bedroom and find the marker"
    tasks: [["update_object_location", ["marker", "bedroom"]], ["get_object", ["marker", "bedroom"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please make your way to the bedroom and locate the marker."}
      - {level: 2, styles: [question], text: "Can you go to the bedroom and find the marker?"}
      - {level: 3, styles: [casual_verb, filler], text: "Hey, head to the bedroom and find the marker."}
  - grammar: thesis
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the cereal bowl from the bookshelf and deliver it to me"
    tasks: [["update_object_location", ["cereal_bowl", "bookshelf"]], ["get_object", ["cereal_bowl", "bookshelf"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["cereal_bowl", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to take the cereal bowl from the bookshelf and deliver it to me?"}
      - {level: 2, styles: [polite, relative], text: "Please bring me the cereal bowl that is on the bookshelf."}
      - {level: 3, styles: [casual_verb], text: "Grab the cereal bowl off the bookshelf and bring it to me."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the waste bin, grasp the pear, and bring it to me."
    tasks: [["update_object_location", ["pear", "waste_bin"]], ["get_object", ["pear", "waste_bin"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["pear", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the waste bin, pick up the pear there, and bring it to me."}
      - {level: 2, styles: [split], text: "Go to the waste bin and pick up the pear. Then bring it to me."}
      - {level: 3, styles: [casual_verb], text: "Head to the waste bin, grab the pear and bring it to me."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the pear from the bookshelf, deliver it to me, and say the day of the week."
    tasks: [["update_object_location", ["pear", "bookshelf"]], ["get_object", ["pear", "bookshelf"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["pear", "current_loc"]], ["wait_for_user_instruction", ["the_day_of_the_week"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you pick up the pear from the bookshelf, deliver it to me, and then tell me the day of the week?"}
      - {level: 2, styles: [split], text: "Take the pear from the bookshelf and bring it to me. After that, say the day of the week."}
      - {level: 3, styles: [casual_verb], text: "Grab the pear from the bookshelf, bring it to me and tell me the day of the week."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the bookshelf, grasp the sparkling water from the storage chest, and deliver it to me."
    tasks: [["go_to_location", ["bookshelf"]], ["update_object_location", ["sparkling_water", "storage_chest"]], ["get_object", ["sparkling_water", "storage_chest"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["sparkling_water", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the bookshelf first, then grasp the sparkling water from the storage chest and deliver it to me."}
      - {level: 2, styles: [split], text: "Go to the bookshelf. Next, take the sparkling water from the storage chest and bring it to me."}
      - {level: 3, styles: [casual_verb], text: "Head to the bookshelf, then grab the sparkling water from the storage chest and bring it to me."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the mug from the pantry, get the apple juice from the writing desk, deliver it to Victor in the breakfast table, and answer a question."
    tasks: [["update_object_location", ["mug", "pantry"]], ["get_object", ["mug", "pantry"]], ["update_object_location", ["apple_juice", "writing_desk"]], ["get_object", ["apple_juice", "writing_desk"]], ["find_person_in_room", ["victor", "breakfast_table"]], ["handover_object", ["apple_juice"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the mug from the pantry, get the apple juice from the writing desk, deliver the apple juice to Victor, who is at the breakfast table, and answer a question."}
      - {level: 2, styles: [ellipsis, split], text: "Take the mug from the pantry and the apple juice from the writing desk. Give the apple juice to Victor at the breakfast table, then answer a question."}
      - {level: 3, styles: [casual_verb], text: "Grab the mug from the pantry, grab the apple juice from the writing desk, hand it to Victor at the breakfast table and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the milk from the pantry, go to the coffee table, and hand it to Mia."
    tasks: [["update_object_location", ["milk", "pantry"]], ["get_object", ["milk", "pantry"]], ["find_person_in_room", ["mia", "coffee_table"]], ["handover_object", ["milk"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please pick up the milk from the pantry, proceed to the coffee table, and hand it to Mia."}
      - {level: 2, styles: [split], text: "Take the milk from the pantry. Go to the coffee table and give it to Mia."}
      - {level: 3, styles: [casual_verb], text: "Grab the milk from the pantry, head to the coffee table and give it to Mia."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the scrub brush from the nightstand, navigate to the dresser, and grasp the scrub brush from the display cabinet."
    tasks: [["update_object_location", ["scrub_brush", "nightstand"]], ["get_object", ["scrub_brush", "nightstand"]], ["go_to_location", ["dresser"]], ["update_object_location", ["scrub_brush", "display_cabinet"]], ["get_object", ["scrub_brush", "display_cabinet"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please get the scrub brush from the nightstand, navigate to the dresser, and then grasp the scrub brush from the display cabinet."}
      - {level: 2, styles: [split], text: "Take the scrub brush from the nightstand and go to the dresser. Then pick up the scrub brush from the display cabinet."}
      - {level: 3, styles: [casual_verb], text: "Grab the scrub brush from the nightstand, head to the dresser, then grab the scrub brush from the display cabinet."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "locate Omar in the writing desk, answer a question, and look for Nora in the refrigerator."
    tasks: [["find_person_in_room", ["omar", "writing_desk"]], ["wait_for_user_instruction", ["a_question"]], ["find_person_in_room", ["nora", "refrigerator"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please locate Omar at the writing desk, answer a question, and then look for Nora, who is at the refrigerator."}
      - {level: 2, styles: [split], text: "Find Omar at the writing desk and answer a question. After that, look for Nora at the refrigerator."}
      - {level: 3, styles: [punctuation], text: "Find Omar at the writing desk, answer a question, then look for Nora at the refrigerator."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "say what day is today, get the sparkling water from the writing desk, hand it to Elena in the bed, and answer a question."
    tasks: [["wait_for_user_instruction", ["what_day_is_today"]], ["update_object_location", ["sparkling_water", "writing_desk"]], ["get_object", ["sparkling_water", "writing_desk"]], ["find_person_in_room", ["elena", "bed"]], ["handover_object", ["sparkling_water"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "First, please say what day is today; then get the sparkling water from the writing desk, hand it to Elena in the bed, and answer a question."}
      - {level: 2, styles: [split], text: "Say what day is today. Then take the sparkling water from the writing desk, give it to Elena in the bed, and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Say what day is today, grab the sparkling water from the writing desk, give it to Elena in the bed and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell something about yourself, grasp the dish soap from the bookshelf, and give it to Victor in the writing desk."
    tasks: [["wait_for_user_instruction", ["something_about_yourself"]], ["update_object_location", ["dish_soap", "bookshelf"]], ["get_object", ["dish_soap", "bookshelf"]], ["find_person_in_room", ["victor", "writing_desk"]], ["handover_object", ["dish_soap"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell something about yourself, then grasp the dish soap from the bookshelf and give it to Victor at the writing desk."}
      - {level: 2, styles: [split, ellipsis], text: "Tell something about yourself. Then take the dish soap from the bookshelf to Victor at the writing desk."}
      - {level: 3, styles: [casual_verb], text: "Tell something about yourself, grab the dish soap off the bookshelf and hand it to Victor at the writing desk."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the pantry, get the mug, and deliver it on the nightstand."
    tasks: [["update_object_location", ["mug", "pantry"]], ["get_object", ["mug", "pantry"]], ["put_object_in_location", ["nightstand", "mug"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you navigate to the pantry, get the mug, and deliver it onto the nightstand?"}
      - {level: 2, styles: [split], text: "Go to the pantry and get the mug. Put it on the nightstand."}
      - {level: 3, styles: [casual_verb], text: "Head to the pantry, grab the mug and drop it on the nightstand."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the side table, take the pear, and put it on the waste bin."
    tasks: [["update_object_location", ["pear", "side_table"]], ["get_object", ["pear", "side_table"]], ["put_object_in_location", ["waste_bin", "pear"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly proceed to the side table, take the pear, and place it on the waste bin."}
      - {level: 2, styles: [reorder], text: "At the side table, take the pear and put it on the waste bin."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, head to the side table, grab the pear and put it on the waste bin."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell the day of the month, find Victor in the bed, and locate Mia in the writing desk."
    tasks: [["wait_for_user_instruction", ["the_day_of_the_month"]], ["find_person_in_room", ["victor", "bed"]], ["find_person_in_room", ["mia", "writing_desk"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell the day of the month, then find Victor in the bed, and locate Mia at the writing desk."}
      - {level: 2, styles: [split, ellipsis], text: "Tell the day of the month. Then find Victor in the bed and Mia at the writing desk."}
      - {level: 3, styles: [punctuation], text: "Say the day of the month, find Victor in the bed, then find Mia at the writing desk."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the writing desk, locate Victor, and answer a question."
    tasks: [["find_person_in_room", ["victor", "writing_desk"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please navigate to the writing desk, locate Victor, and answer a question?"}
      - {level: 2, styles: [reorder], text: "Find Victor at the writing desk and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Head to the writing desk, find Victor and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "find Lucia in the coffee table, answer a question, and take the cookies from the counter."
    tasks: [["find_person_in_room", ["lucia", "coffee_table"]], ["wait_for_user_instruction", ["a_question"]], ["update_object_location", ["cookies", "counter"]], ["get_object", ["cookies", "counter"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please find Lucia at the coffee table, answer a question, and then take the cookies from the counter."}
      - {level: 2, styles: [split], text: "Find Lucia at the coffee table and answer a question. Then take the cookies from the counter."}
      - {level: 3, styles: [casual_verb], text: "Find Lucia at the coffee table, answer a question, then grab the cookies from the counter."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the apple juice from the coffee table, hand it to me, and look for Victor in the couch."
    tasks: [["update_object_location", ["apple_juice", "coffee_table"]], ["get_object", ["apple_juice", "coffee_table"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["apple_juice", "current_loc"]], ["find_person_in_room", ["victor", "couch"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you get the apple juice from the coffee table, hand it to me, and then look for Victor on the couch?"}
      - {level: 2, styles: [relative, contraction, split], text: "Bring me the apple juice that's on the coffee table. Then look for Victor on the couch."}
      - {level: 3, styles: [casual_verb], text: "Grab the apple juice from the coffee table, give it to me, then look for Victor on the couch."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the milk from the bookshelf, get the pear from the nightstand, and deliver it on the side table."
    tasks: [["update_object_location", ["milk", "bookshelf"]], ["get_object", ["milk", "bookshelf"]], ["update_object_location", ["pear", "nightstand"]], ["get_object", ["pear", "nightstand"]], ["put_object_in_location", ["side_table", "pear"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please pick up the milk from the bookshelf, get the pear from the nightstand, and deliver the pear onto the side table."}
      - {level: 2, styles: [ellipsis], text: "Pick up the milk from the bookshelf and the pear from the nightstand, then put the pear on the side table."}
      - {level: 3, styles: [casual_verb], text: "Grab the milk from the bookshelf, grab the pear from the nightstand and put it on the side table."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the banana from the counter, pick up the apple juice from the writing desk, and tell the time."
    tasks: [["update_object_location", ["banana", "counter"]], ["get_object", ["banana", "counter"]], ["update_object_location", ["apple_juice", "writing_desk"]], ["get_object", ["apple_juice", "writing_desk"]], ["wait_for_user_instruction", ["the_time"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please pick up the banana from the counter, then pick up the apple juice from the writing desk, and tell the time."}
      - {level: 2, styles: [ellipsis], text: "Pick up the banana from the counter and the apple juice from the writing desk, then tell the time."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab the banana from the counter and the apple juice from the writing desk, then say the time."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the counter, find Felix in the refrigerator, and answer a question."
    tasks: [["go_to_location", ["counter"]], ["find_person_in_room", ["felix", "refrigerator"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go to the counter, then find Felix at the refrigerator and answer a question."}
      - {level: 2, styles: [split], text: "Go to the counter first. Then find Felix at the refrigerator and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Head to the counter, find Felix at the refrigerator, and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the saucer from the storage chest, navigate to the waste bin, and go to the display cabinet."
    tasks: [["update_object_location", ["saucer", "storage_chest"]], ["get_object", ["saucer", "storage_chest"]], ["go_to_location", ["waste_bin"]], ["go_to_location", ["display_cabinet"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please pick up the saucer from the storage chest, navigate to the waste bin, and then go to the display cabinet."}
      - {level: 2, styles: [split, ellipsis], text: "Take the saucer from the storage chest. Go to the waste bin, and after that to the display cabinet."}
      - {level: 3, styles: [casual_verb], text: "Grab the saucer from the storage chest, head to the waste bin, then go to the display cabinet."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "locate Jonas in the couch, grasp the cookies from the coffee table, and put it on the side table."
    tasks: [["find_person_in_room", ["jonas", "couch"]], ["update_object_location", ["cookies", "coffee_table"]], ["get_object", ["cookies", "coffee_table"]], ["put_object_in_location", ["side_table", "cookies"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please locate Jonas on the couch, then grasp the cookies from the coffee table and put them on the side table."}
      - {level: 2, styles: [split, ellipsis], text: "Find Jonas on the couch. Then take the cookies from the coffee table to the side table."}
      - {level: 3, styles: [casual_verb], text: "Find Jonas on the couch, grab the cookies from the coffee table and put them on the side table."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the writing desk, pick up the dish soap from the waste bin, and place it on the coffee table."
    tasks: [["go_to_location", ["writing_desk"]], ["update_object_location", ["dish_soap", "waste_bin"]], ["get_object", ["dish_soap", "waste_bin"]], ["put_object_in_location", ["coffee_table", "dish_soap"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please navigate to the writing desk, pick up the dish soap from the waste bin, and place it on the coffee table?"}
      - {level: 2, styles: [split], text: "Go to the writing desk. Then take the dish soap from the waste bin and put it on the coffee table."}
      - {level: 3, styles: [casual_verb], text: "Head to the writing desk, then grab the dish soap from the waste bin and put it on the coffee table."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell your team's country, take the granola bar from the coffee table, and navigate to the storage chest."
    tasks: [["wait_for_user_instruction", ["your_teams_country"]], ["update_object_location", ["granola_bar", "coffee_table"]], ["get_object", ["granola_bar", "coffee_table"]], ["go_to_location", ["storage_chest"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell your team's country, take the granola bar from the coffee table, and then navigate to the storage chest."}
      - {level: 2, styles: [split], text: "Tell your team's country. Next, take the granola bar from the coffee table and go to the storage chest."}
      - {level: 3, styles: [casual_verb], text: "Say your team's country, grab the granola bar from the coffee table and head to the storage chest."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the bookshelf, say a joke, and grasp the stapler from the counter."
    tasks: [["go_to_location", ["bookshelf"]], ["wait_for_user_instruction", ["a_joke"]], ["update_object_location", ["stapler", "counter"]], ["get_object", ["stapler", "counter"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go to the bookshelf, say a joke, and then grasp the stapler from the counter."}
      - {level: 2, styles: [split], text: "Go to the bookshelf and tell a joke. Then pick up the stapler from the counter."}
      - {level: 3, styles: [casual_verb], text: "Head to the bookshelf, tell a joke, then grab the stapler from the counter."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "pick up the cookies from the breakfast table, place it on the coffee table, and go to the breakfast table."
    tasks: [["update_object_location", ["cookies", "breakfast_table"]], ["get_object", ["cookies", "breakfast_table"]], ["put_object_in_location", ["coffee_table", "cookies"]], ["go_to_location", ["breakfast_table"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please pick up the cookies from the breakfast table, place them on the coffee table, and then go to the breakfast table."}
      - {level: 2, styles: [ellipsis, split], text: "Move the cookies from the breakfast table to the coffee table. Then go back to the breakfast table."}
      - {level: 3, styles: [casual_verb], text: "Grab the cookies from the breakfast table, put them on the coffee table, then head to the breakfast table."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for Sara in the breakfast table, answer a question, and tell what day is tomorrow."
    tasks: [["find_person_in_room", ["sara", "breakfast_table"]], ["wait_for_user_instruction", ["a_question"]], ["wait_for_user_instruction", ["what_day_is_tomorrow"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you look for Sara at the breakfast table, answer a question, and tell what day is tomorrow?"}
      - {level: 2, styles: [split], text: "Look for Sara at the breakfast table and answer a question. Then tell what day is tomorrow."}
      - {level: 3, styles: [punctuation], text: "Find Sara at the breakfast table, answer a question, then say what day is tomorrow."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell a joke, grasp the sparkling water from the side table, and tell something about yourself."
    tasks: [["wait_for_user_instruction", ["a_joke"]], ["update_object_location", ["sparkling_water", "side_table"]], ["get_object", ["sparkling_water", "side_table"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell a joke, then grasp the sparkling water from the side table, and finally tell something about yourself."}
      - {level: 2, styles: [split], text: "Tell a joke. Pick up the sparkling water from the side table, then tell something about yourself."}
      - {level: 3, styles: [casual_verb], text: "Tell a joke, grab the sparkling water from the side table and tell something about yourself."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "get the milk from the coffee table, take the mug from the display cabinet, and pick up the pear from the coffee table."
    tasks: [["update_object_location", ["milk", "coffee_table"]], ["get_object", ["milk", "coffee_table"]], ["update_object_location", ["mug", "display_cabinet"]], ["get_object", ["mug", "display_cabinet"]], ["update_object_location", ["pear", "coffee_table"]], ["get_object", ["pear", "coffee_table"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please get the milk from the coffee table, take the mug from the display cabinet, and then pick up the pear from the coffee table."}
      - {level: 2, styles: [ellipsis], text: "Get the milk from the coffee table, the mug from the display cabinet, and the pear from the coffee table."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab the milk from the coffee table, then the mug from the display cabinet, then the pear from the coffee table."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the coffee table, look for Elena in the breakfast table, and go to the nightstand."
    tasks: [["go_to_location", ["coffee_table"]], ["find_person_in_room", ["elena", "breakfast_table"]], ["go_to_location", ["nightstand"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the coffee table, look for Elena at the breakfast table, and then go to the nightstand."}
      - {level: 2, styles: [split], text: "Go to the coffee table. Look for Elena at the breakfast table, then go to the nightstand."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, head to the coffee table, look for Elena at the breakfast table, then go to the nightstand."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for Sara in the breakfast table, take the cookies from the bookshelf, and deliver it to Elena in the bed."
    tasks: [["find_person_in_room", ["sara", "breakfast_table"]], ["update_object_location", ["cookies", "bookshelf"]], ["get_object", ["cookies", "bookshelf"]], ["find_person_in_room", ["elena", "bed"]], ["handover_object", ["cookies"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please look for Sara at the breakfast table, then take the cookies from the bookshelf and deliver them to Elena in the bed."}
      - {level: 2, styles: [split, ellipsis], text: "Look for Sara at the breakfast table. Then take the cookies from the bookshelf to Elena in the bed."}
      - {level: 3, styles: [casual_verb], text: "Find Sara at the breakfast table, grab the cookies from the bookshelf and give them to Elena in the bed."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp the apple juice from the side table, give it to Elena in the armchair, and take the pear from the writing desk."
    tasks: [["update_object_location", ["apple_juice", "side_table"]], ["get_object", ["apple_juice", "side_table"]], ["find_person_in_room", ["elena", "armchair"]], ["handover_object", ["apple_juice"]], ["update_object_location", ["pear", "writing_desk"]], ["get_object", ["pear", "writing_desk"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please grasp the apple juice from the side table, give it to Elena in the armchair, and then take the pear from the writing desk."}
      - {level: 2, styles: [split], text: "Take the apple juice from the side table and give it to Elena in the armchair. After that, take the pear from the writing desk."}
      - {level: 3, styles: [casual_verb], text: "Grab the apple juice from the side table, hand it to Elena in the armchair, then grab the pear from the writing desk."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the bed, find Jonas, and answer a question."
    tasks: [["find_person_in_room", ["jonas", "bed"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you go to the bed, find Jonas, and answer a question?"}
      - {level: 2, styles: [reorder], text: "Find Jonas at the bed and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Head to the bed, find Jonas and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the saucer from the nightstand, say a joke, and tell a joke."
    tasks: [["update_object_location", ["saucer", "nightstand"]], ["get_object", ["saucer", "nightstand"]], ["wait_for_user_instruction", ["a_joke"]], ["wait_for_user_instruction", ["a_joke"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please take the saucer from the nightstand, say a joke, and then tell a joke."}
      - {level: 2, styles: [split], text: "Take the saucer from the nightstand. Say a joke and then tell a joke."}
      - {level: 3, styles: [casual_verb], text: "Grab the saucer from the nightstand, say a joke, then tell a joke."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell your team's country, take the dish soap from the counter, deliver it to me, and answer a question."
    tasks: [["wait_for_user_instruction", ["your_teams_country"]], ["update_object_location", ["dish_soap", "counter"]], ["get_object", ["dish_soap", "counter"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["dish_soap", "current_loc"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell your team's country, take the dish soap from the counter, deliver it to me, and answer a question."}
      - {level: 2, styles: [split, relative, contraction], text: "Tell your team's country. Then bring me the dish soap that's on the counter and answer a question."}
      - {level: 3, styles: [casual_verb], text: "Say your team's country, grab the dish soap from the counter, bring it to me and answer a question."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the breakfast table, take the pear from the counter, and tell your team's affiliation."
    tasks: [["go_to_location", ["breakfast_table"]], ["update_object_location", ["pear", "counter"]], ["get_object", ["pear", "counter"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you go to the breakfast table, take the pear from the counter, and tell your team's affiliation?"}
      - {level: 2, styles: [split], text: "Go to the breakfast table. Then take the pear from the counter and tell your team's affiliation."}
      - {level: 3, styles: [casual_verb], text: "Head to the breakfast table, grab the pear from the counter and say your team's affiliation."}
  - grammar: 2016-cat1
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell the time, look for Sara in the coffee table, and tell your team's name."
    tasks: [["wait_for_user_instruction", ["the_time"]], ["find_person_in_room", ["sara", "coffee_table"]], ["wait_for_user_instruction", ["your_teams_name"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell the time, look for Sara at the coffee table, and then tell your team's name."}
      - {level: 2, styles: [split], text: "Tell the time. Then look for Sara at the coffee table and tell your team's name."}
      - {level: 3, styles: [punctuation], text: "Say the time, find Sara at the coffee table, then tell your team's name."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "answer the quiz of the person pointing to the left in the study"
    structure: answerToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "study", "pointing_left"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please answer the quiz of the person who is pointing to the left in the study."}
      - {level: 2, styles: [reorder], text: "In the study, answer the quiz of the person pointing to the left."}
      - {level: 3, styles: [question], text: "Can you answer the quiz of the person pointing to the left in the study?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "give me a cereal bowl from the pantry"
    structure: bringMeObjFromPlcmt
    tasks: [["update_object_location", ["cereal_bowl", "pantry"]], ["get_object", ["cereal_bowl", "pantry"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["cereal_bowl", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please bring me a cereal bowl from the pantry?"}
      - {level: 2, styles: [reorder], text: "From the pantry, give me a cereal bowl."}
      - {level: 3, styles: [casual_verb], text: "Grab me a cereal bowl from the pantry."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me how many people in the living room are wearing blue sweaters"
    structure: countClothPrsInRoom
    tasks: [["count_people", ["living_room", "blue", "sweater"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please tell me the number of people in the living room who are wearing blue sweaters."}
      - {level: 2, styles: [question], text: "How many people in the living room are wearing blue sweaters?"}
      - {level: 3, styles: [question, reorder], text: "How many people are wearing blue sweaters in the living room?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me how many drinks there are on the pantry"
    structure: countObjOnPlcmt
    tasks: [["count_objects", ["drinks", "pantry"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly count the drinks on the pantry and tell me how many there are."}
      - {level: 2, styles: [question], text: "How many drinks are there on the pantry?"}
      - {level: 3, styles: [question, ellipsis], text: "How many drinks are on the pantry?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me how many persons pointing to the right are in the study"
    structure: countPrsInRoom
    tasks: [["count_people", ["study", "pointing_right"]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "Please tell me how many persons in the study are pointing to the right."}
      - {level: 2, styles: [question], text: "How many persons pointing to the right are in the study?"}
      - {level: 3, styles: [question, reorder], text: "In the study, how many people are pointing to the right?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a granola bar in the kitchen then get it and bring it to lucia in the bedroom"
    structure: findObjInRoom+takeObj+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["granola_bar", "kitchen"]], ["get_object", ["granola_bar", "kitchen"]], ["find_person_in_room", ["lucia", "bedroom"]], ["handover_object", ["granola_bar"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please look for a granola bar in the kitchen; then get it and bring it to Lucia in the bedroom."}
      - {level: 2, styles: [split, ellipsis], text: "Find a granola bar in the kitchen. Take it to Lucia in the bedroom."}
      - {level: 3, styles: [casual_verb], text: "Grab a granola bar from the kitchen and bring it to Lucia in the bedroom."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "find a dish in the kitchen then grasp it and give it to the sitting person in the bedroom"
    structure: findObjInRoom+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["dishes", "kitchen"]], ["get_object", ["dishes", "kitchen"]], ["find_person_in_room", ["man", "bedroom", "sitting"]], ["handover_object", ["dishes"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please find a dish in the kitchen, pick it up, and give it to the person who is sitting in the bedroom."}
      - {level: 2, styles: [split, casual_verb], text: "Find a dish in the kitchen and grab it. Then give it to the sitting person in the bedroom."}
      - {level: 3, styles: [ellipsis], text: "Take a dish from the kitchen to the sitting person in the bedroom."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "locate a cleaning supply in the study then get it and throw it in the trash"
    structure: findObjInRoom+takeObj+putObjInTrash
    tasks: [["update_object_location", ["cleaning_supplies", "study"]], ["get_object", ["cleaning_supplies", "study"]], ["put_object_in_location", ["waste_bin", "cleaning_supplies"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please locate a cleaning supply in the study, then pick it up and throw it in the trash."}
      - {level: 2, styles: [reorder], text: "In the study, find a cleaning supply, take it, and throw it in the trash."}
      - {level: 3, styles: [casual_verb], text: "Grab a cleaning supply from the study and toss it in the trash."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a waving person in the kitchen and answer a question"
    structure: findPrsInRoom+answerQuestion
    tasks: [["find_person_in_room", ["man", "kitchen", "waving"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please look for a person who is waving in the kitchen and answer a question."}
      - {level: 2, styles: [reorder], text: "In the kitchen, find a waving person and answer a question."}
      - {level: 3, styles: [question], text: "Can you find a waving person in the kitchen and answer a question?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a waving person in the hallway and follow them to the study"
    structure: findPrsInRoom+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "hallway", "waving"]], ["follow_person", ["man", "study"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please look for a waving person in the hallway and follow them to the study?"}
      - {level: 2, styles: [relative, described], text: "Find the person who is waving in the hallway and follow them to the study."}
      - {level: 3, styles: [split], text: "Find a waving person in the hallway. Follow them to the study."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "look for a standing person in the living room and take them to the writing desk"
    structure: findPrsInRoom+guidePrsToBeacon
    tasks: [["find_person_in_room", ["man", "living_room", "standing"]], ["guide_person", ["man", "writing_desk"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please look for a person who is standing in the living room and escort them to the writing desk."}
      - {level: 2, styles: [reorder], text: "In the living room, find a standing person and guide them to the writing desk."}
      - {level: 3, styles: [casual_verb], text: "Find a standing person in the living room and walk them to the writing desk."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "locate a person pointing to the right in the bedroom and tell your teams country"
    structure: findPrsInRoom+talkInfo
    tasks: [["find_person_in_room", ["man", "bedroom", "pointing_right"]], ["wait_for_user_instruction", ["your_teams_country"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please locate a person pointing to the right in the bedroom and tell them your teams country."}
      - {level: 2, styles: [relative, reorder], text: "Find the person in the bedroom who is pointing to the right and tell your teams country."}
      - {level: 3, styles: [punctuation], text: "Find a person pointing to the right in the bedroom, then tell your teams country."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "follow omar from the writing desk to the living room"
    structure: followNameFromBeacToRoom
    tasks: [["find_person_in_room", ["omar", "writing_desk"]], ["follow_person", ["omar", "living_room"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please follow Omar from the writing desk to the living room?"}
      - {level: 2, styles: [split, pronoun], text: "Go to the writing desk and find Omar. Then follow him to the living room."}
      - {level: 3, styles: [reorder], text: "Starting at the writing desk, follow Omar to the living room."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "follow the standing person at the couch"
    structure: followPrsAtLoc
    tasks: [["find_person_in_room", ["man", "couch", "standing"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please follow the person who is standing at the couch."}
      - {level: 2, styles: [reorder, contraction, punctuation, pronoun], text: "There's a standing person at the couch — follow them."}
      - {level: 3, styles: [casual_verb], text: "Go follow the standing person at the couch."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the armchair then locate a milk and fetch it and bring it to me"
    structure: goToLoc+findObj+takeObj+deliverObjToMe
    tasks: [["update_object_location", ["milk", "armchair"]], ["get_object", ["milk", "armchair"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["milk", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the armchair, locate a milk, fetch it, and bring it to me."}
      - {level: 2, styles: [split, ellipsis], text: "Go to the armchair and find a milk. Then bring it to me."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Head to the armchair and grab me a milk."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the living room then look for a scrub brush and take it and give it to the person raising their right arm in the kitchen"
    structure: goToLoc+findObj+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["scrub_brush", "living_room"]], ["get_object", ["scrub_brush", "living_room"]], ["find_person_in_room", ["man", "kitchen", "raising_right_arm"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the living room, look for a scrub brush, take it, and give it to the person who is raising their right arm in the kitchen."}
      - {level: 2, styles: [split], text: "Go to the living room and find a scrub brush. Take it to the person raising their right arm in the kitchen."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab a scrub brush from the living room and give it to the person raising their right arm in the kitchen."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the refrigerator then look for a milk and fetch it and place it on the nightstand"
    structure: goToLoc+findObj+takeObj+placeObjOnPlcmt
    tasks: [["update_object_location", ["milk", "refrigerator"]], ["get_object", ["milk", "refrigerator"]], ["put_object_in_location", ["nightstand", "milk"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please go to the refrigerator, look for a milk, fetch it, and place it on the nightstand."}
      - {level: 2, styles: [reorder, ellipsis], text: "At the refrigerator, find a milk and put it on the nightstand."}
      - {level: 3, styles: [casual_verb], text: "Grab a milk from the refrigerator and put it on the nightstand."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the armchair then locate a lemon and get it and throw it in the trash"
    structure: goToLoc+findObj+takeObj+putObjInTrash
    tasks: [["update_object_location", ["lemon", "armchair"]], ["get_object", ["lemon", "armchair"]], ["put_object_in_location", ["waste_bin", "lemon"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you navigate to the armchair, locate a lemon, pick it up, and throw it in the trash?"}
      - {level: 2, styles: [split, ellipsis], text: "Go to the armchair and find a lemon. Then throw it in the trash."}
      - {level: 3, styles: [casual_verb], text: "Grab a lemon from the armchair and toss it in the trash."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the waste bin then locate the sitting person and answer a quiz"
    structure: goToLoc+findPrs+answerQuestion
    tasks: [["find_person_in_room", ["man", "waste_bin", "sitting"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Please go to the waste bin, locate the person who is sitting there, and answer a quiz."}
      - {level: 2, styles: [split], text: "Go to the waste bin. Find the sitting person and answer a quiz."}
      - {level: 3, styles: [casual_verb], text: "Head to the waste bin, find the sitting person and answer a quiz."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the breakfast table then locate the person pointing to the right and follow them to the armchair"
    structure: goToLoc+findPrs+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "breakfast_table", "pointing_right"]], ["follow_person", ["man", "armchair"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the breakfast table, locate the person who is pointing to the right, and follow them to the armchair."}
      - {level: 2, styles: [reorder], text: "At the breakfast table, find the person pointing to the right and follow them to the armchair."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, head to the breakfast table, find the person pointing to the right, and follow them to the armchair."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the nightstand then find the person pointing to the left and tell your teams name"
    structure: goToLoc+findPrs+talkInfo
    tasks: [["find_person_in_room", ["man", "nightstand", "pointing_left"]], ["wait_for_user_instruction", ["your_teams_name"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please navigate to the nightstand, find the person pointing to the left, and tell them your teams name."}
      - {level: 2, styles: [split], text: "Go to the nightstand. Find the person pointing to the left and tell your teams name."}
      - {level: 3, styles: [reorder, relative, contraction], text: "Tell your teams name to the person at the nightstand who's pointing to the left."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the storage chest then meet jonas and follow them to the display cabinet"
    structure: goToLoc+meetName+followPrsToRoom
    tasks: [["meet_person", ["jonas", "storage_chest"]], ["follow_person", ["jonas", "display_cabinet"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to the storage chest, meet Jonas there, and follow him to the display cabinet."}
      - {level: 2, styles: [split], text: "Go to the storage chest and meet Jonas. Then follow Jonas to the display cabinet."}
      - {level: 3, styles: [casual_verb], text: "Head to the storage chest, meet Jonas and follow them to the display cabinet."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "go to the bookshelf then meet elena and take them to the counter"
    structure: goToLoc+meetName+guidePrsToBeacon
    tasks: [["meet_person", ["elena", "bookshelf"]], ["guide_person", ["elena", "counter"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to the bookshelf, meet Elena, and then escort her to the counter."}
      - {level: 2, styles: [reorder, pronoun], text: "Meet Elena at the bookshelf and guide her to the counter."}
      - {level: 3, styles: [casual_verb], text: "Head to the bookshelf, meet Elena and walk her to the counter."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "navigate to the couch then meet jonas and tell your teams affiliation"
    structure: goToLoc+meetName+talkInfo
    tasks: [["meet_person", ["jonas", "couch"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you navigate to the couch, meet Jonas, and tell him your teams affiliation?"}
      - {level: 2, styles: [reorder], text: "Meet Jonas at the couch and tell your teams affiliation."}
      - {level: 3, styles: [casual_verb], text: "Head to the couch, meet Jonas and tell your teams affiliation."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "salute the person wearing a blue t shirt in the living room and answer a question"
    structure: greetClothDscInRm+answerQuestion
    tasks: [["find_person_in_room", ["man", "living_room", "blue", "t_shirt"]], ["greet_person", ["man"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, reorder], text: "Please salute the person in the living room who is wearing a blue t shirt, and answer a question."}
      - {level: 2, styles: [casual_verb], text: "Say hi to the person wearing a blue t shirt in the living room and answer a question."}
      - {level: 3, styles: [split], text: "Greet the person wearing a blue t shirt in the living room. Then answer a question."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "greet the person wearing a yellow coat in the kitchen and follow them"
    structure: greetClothDscInRm+followPrs
    tasks: [["find_person_in_room", ["man", "kitchen", "yellow", "coat"]], ["greet_person", ["man"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please greet the person who is wearing a yellow coat in the kitchen, and then follow them."}
      - {level: 2, styles: [reorder], text: "In the kitchen, greet the person wearing a yellow coat and follow them."}
      - {level: 3, styles: [casual_verb, described], text: "Say hello to the person in the yellow coat in the kitchen and follow them."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "introduce yourself to the person wearing a black shirt in the study and tell your teams affiliation"
    structure: greetClothDscInRm+talkInfo
    tasks: [["find_person_in_room", ["man", "study", "black", "shirt"]], ["greet_person", ["man"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please introduce yourself to the person wearing a black shirt in the study and tell them your teams affiliation."}
      - {level: 2, styles: [reorder, relative, contraction], text: "In the study, introduce yourself to the person who's wearing a black shirt and tell your teams affiliation."}
      - {level: 3, styles: [split], text: "Introduce yourself to the person wearing a black shirt in the study. Tell your teams affiliation."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "say hello to felix in the study and follow them to the kitchen"
    structure: greetNameInRm+followPrsToRoom
    tasks: [["find_person_in_room", ["felix", "study"]], ["greet_person", ["felix"]], ["follow_person", ["felix", "kitchen"]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Could you please say hello to Felix in the study and then follow him to the kitchen?"}
      - {level: 2, styles: [reorder, pronoun], text: "In the study, greet Felix and follow him to the kitchen."}
      - {level: 3, styles: [casual_verb], text: "Say hi to Felix in the study and follow them to the kitchen."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "salute sara in the living room and escort them to the study"
    structure: greetNameInRm+guidePrsToBeacon
    tasks: [["find_person_in_room", ["sara", "living_room"]], ["greet_person", ["sara"]], ["guide_person", ["sara", "study"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please salute Sara in the living room and escort her to the study."}
      - {level: 2, styles: [split], text: "Greet Sara in the living room. Then escort her to the study."}
      - {level: 3, styles: [casual_verb, pronoun], text: "Say hi to Sara in the living room and walk her to the study."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "take the person wearing a white shirt from the counter to the refrigerator"
    structure: guideClothPrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "counter", "white", "shirt"]], ["guide_person", ["man", "refrigerator"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please escort the person who is wearing a white shirt from the counter to the refrigerator."}
      - {level: 2, styles: [split], text: "Find the person wearing a white shirt at the counter. Guide them to the refrigerator."}
      - {level: 3, styles: [casual_verb, described], text: "Walk the person in the white shirt from the counter to the refrigerator."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "escort victor from the refrigerator to the bookshelf"
    structure: guideNameFromBeacToBeac
    tasks: [["find_person_in_room", ["victor", "refrigerator"]], ["guide_person", ["victor", "bookshelf"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please escort Victor from the refrigerator to the bookshelf?"}
      - {level: 2, styles: [pronoun], text: "Find Victor at the refrigerator and guide him to the bookshelf."}
      - {level: 3, styles: [casual_verb], text: "Walk Victor from the refrigerator to the bookshelf."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "guide the person raising their left arm from the storage chest to the couch"
    structure: guidePrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "storage_chest", "raising_left_arm"]], ["guide_person", ["man", "couch"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please guide the person who is raising their left arm from the storage chest to the couch."}
      - {level: 2, styles: [reorder], text: "From the storage chest, guide the person raising their left arm to the couch."}
      - {level: 3, styles: [casual_verb], text: "Walk the person raising their left arm from the storage chest over to the couch."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "meet sara at the writing desk then look for them in the bedroom"
    structure: meetNameAtLocThenFindInRm
    tasks: [["meet_person", ["sara", "writing_desk"]], ["find_person_in_room", ["sara", "bedroom"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please meet Sara at the writing desk and afterwards look for her in the bedroom."}
      - {level: 2, styles: [split, pronoun], text: "Meet Sara at the writing desk. Then look for her in the bedroom."}
      - {level: 3, styles: [punctuation, pronoun], text: "Meet Sara at the writing desk, then find her in the bedroom."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "meet lucia in the study and answer a quiz"
    structure: meetPrsAtBeac+answerQuestion
    tasks: [["meet_person", ["lucia", "study"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please meet Lucia in the study and answer a quiz?"}
      - {level: 2, styles: [reorder], text: "In the study, meet Lucia and answer a quiz."}
      - {level: 3, styles: [casual_verb], text: "Go meet Lucia in the study and answer a quiz."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "meet mia in the living room and follow them to the bookshelf"
    structure: meetPrsAtBeac+followPrsToRoom
    tasks: [["meet_person", ["mia", "living_room"]], ["follow_person", ["mia", "bookshelf"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please meet Mia in the living room and then follow her to the bookshelf."}
      - {level: 2, styles: [split], text: "Meet Mia in the living room. Follow her to the bookshelf."}
      - {level: 3, styles: [reorder, pronoun], text: "Follow Mia to the bookshelf after meeting her in the living room."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "meet victor in the hallway and lead them to the counter"
    structure: meetPrsAtBeac+guidePrsToBeacon
    tasks: [["meet_person", ["victor", "hallway"]], ["guide_person", ["victor", "counter"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please meet Victor in the hallway and lead him to the counter?"}
      - {level: 2, styles: [reorder], text: "In the hallway, meet Victor and guide him to the counter."}
      - {level: 3, styles: [casual_verb], text: "Meet Victor in the hallway and walk him to the counter."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "grasp a saucer from the waste bin and bring it to me"
    structure: takeObjFromPlcmt+deliverObjToMe
    tasks: [["update_object_location", ["saucer", "waste_bin"]], ["get_object", ["saucer", "waste_bin"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["saucer", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please grasp a saucer from the waste bin and bring it to me?"}
      - {level: 2, styles: [reorder, ellipsis], text: "Bring me a saucer from the waste bin."}
      - {level: 3, styles: [casual_verb], text: "Grab me a saucer from the waste bin."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "take a scrub brush from the breakfast table and give it to elena in the living room"
    structure: takeObjFromPlcmt+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["scrub_brush", "breakfast_table"]], ["get_object", ["scrub_brush", "breakfast_table"]], ["find_person_in_room", ["elena", "living_room"]], ["handover_object", ["scrub_brush"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take a scrub brush from the breakfast table and give it to Elena, who is in the living room."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "Elena is in the living room; take her a scrub brush from the breakfast table."}
      - {level: 3, styles: [casual_verb], text: "Grab a scrub brush from the breakfast table and hand it to Elena in the living room."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "fetch a cleaning supply from the nightstand and put it on the coffee table"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [["update_object_location", ["cleaning_supplies", "nightstand"]], ["get_object", ["cleaning_supplies", "nightstand"]], ["put_object_in_location", ["coffee_table", "cleaning_supplies"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please fetch a cleaning supply from the nightstand and place it on the coffee table."}
      - {level: 2, styles: [ellipsis], text: "Move a cleaning supply from the nightstand to the coffee table."}
      - {level: 3, styles: [casual_verb], text: "Grab a cleaning supply off the nightstand and put it on the coffee table."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "get a milk from the storage chest and throw it in the trash"
    structure: takeObjFromPlcmt+putObjInTrash
    tasks: [["update_object_location", ["milk", "storage_chest"]], ["get_object", ["milk", "storage_chest"]], ["put_object_in_location", ["waste_bin", "milk"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you get a milk from the storage chest and throw it in the trash, please?"}
      - {level: 2, styles: [relative, contraction], text: "Throw the milk that's on the storage chest in the trash."}
      - {level: 3, styles: [casual_verb], text: "Grab a milk from the storage chest and toss it in the trash."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell something about yourself to the person raising their left arm in the bedroom"
    structure: talkInfoToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "bedroom", "raising_left_arm"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please tell something about yourself to the person who is raising their left arm in the bedroom."}
      - {level: 2, styles: [split, pronoun], text: "Find the person raising their left arm in the bedroom. Tell them something about yourself."}
      - {level: 3, styles: [reorder], text: "Tell the person raising their left arm in the bedroom something about yourself."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me what is the largest cleaning supply on the coffee table"
    structure: tellCatPropOnPlcmt
    tasks: [["tell_extreme_object", ["largest", "coffee_table", "cleaning_supplies"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell me which is the largest cleaning supply on the coffee table."}
      - {level: 2, styles: [question], text: "What is the largest cleaning supply on the coffee table?"}
      - {level: 3, styles: [question, contraction], text: "What's the largest cleaning supply on the coffee table?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me what is the lightest object on the writing desk"
    structure: tellObjPropOnPlcmt
    tasks: [["tell_extreme_object", ["lightest", "writing_desk"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you tell me what the lightest object on the writing desk is?"}
      - {level: 2, styles: [question, reorder], text: "On the writing desk, which object is the lightest?"}
      - {level: 3, styles: [question, contraction], text: "What's the lightest object on the writing desk?"}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell the pose of the person at the breakfast table to the person at the display cabinet"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [["tell_person_info", ["pose", "breakfast_table", "display_cabinet"]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "Please tell the person at the display cabinet the pose of the person at the breakfast table."}
      - {level: 2, styles: [split, pronoun], text: "Check the pose of the person at the breakfast table. Then tell it to the person at the display cabinet."}
      - {level: 3, styles: [casual_verb, reorder], text: "Let the person at the display cabinet know the pose of the person at the breakfast table."}
  - grammar: gpsr2024
    arena: docs/evaluation/arena_unseen.yaml
    original: "tell me the pose of the person at the coffee table"
    structure: tellPrsInfoInLoc
    tasks: [["tell_person_info", ["pose", "coffee_table"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me the pose of the person at the coffee table?"}
      - {level: 2, styles: [question], text: "What is the pose of the person at the coffee table?"}
      - {level: 3, styles: [question, contraction], text: "What's the pose of the person at the coffee table?"}
