# Held-out set: rewordings, at the three levels of the 2026 rule, of generated commands (the
# thesis grammar, 2016 Category I, the 2024-2026 set) in the harbour_flat arena, drawn with
# seeds no other set uses, with the task list of the command each rewords.
# Each command has three rewordings as an LLM paraphraser would write them under the 2026
# RoboCup@Home GPSR rule: level 1 the most complex or formal, each next level simpler and more
# natural. Named entities are kept as in the original; the same tasks in the same order remain
# the right answer. Styles name the kinds of rewording each text uses.
items:
  - grammar: thesis
    arena: harbour_flat
    original: "navigate to the washroom and find the towel"
    tasks: [[update_object_location, [towel, washroom]], [get_object, [towel, washroom]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I would like you to proceed to the washroom and, once there, locate the towel."}
      - {level: 2, styles: [casual_verb], text: "Head over to the washroom and look for the towel."}
      - {level: 3, styles: [question, split, contraction], text: "Can you find the towel? It's in the washroom."}
  - grammar: thesis
    arena: harbour_flat
    original: "get into the saloon and find the oatmeal"
    tasks: [[update_object_location, [oatmeal, saloon]], [get_object, [oatmeal, saloon]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please enter the saloon; once inside, your task is to find the oatmeal."}
      - {level: 2, styles: [reorder], text: "In the saloon, find the oatmeal."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, pop into the saloon and find the oatmeal."}
  - grammar: thesis
    arena: harbour_flat
    original: "get into the cabin and look for the oatmeal"
    tasks: [[update_object_location, [oatmeal, cabin]], [get_object, [oatmeal, cabin]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please go into the cabin and search for the oatmeal?"}
      - {level: 2, styles: [split], text: "Go into the cabin. Look for the oatmeal there."}
      - {level: 3, styles: [casual_verb, filler], text: "Hop in the cabin and look for the oatmeal, 'kay?"}
  - grammar: thesis
    arena: harbour_flat
    original: "go to the galley and find the towel"
    tasks: [[update_object_location, [towel, galley]], [get_object, [towel, galley]]]
    rewordings:
      - {level: 1, styles: [polite], text: "It would be appreciated if you could make your way to the galley and find the towel."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "The towel: go to the galley and find it."}
      - {level: 3, styles: [filler, casual_verb], text: "Um, swing by the galley and find the towel for me."}
  - grammar: thesis
    arena: harbour_flat
    original: "reach the vestibule and look for the towel"
    tasks: [[update_object_location, [towel, vestibule]], [get_object, [towel, vestibule]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly proceed to the vestibule, and once you have arrived, look for the towel."}
      - {level: 2, styles: [question], text: "Can you get to the vestibule and look for the towel?"}
      - {level: 3, styles: [ellipsis, punctuation], text: "Vestibule - look around for the towel."}
  - grammar: thesis
    arena: harbour_flat
    original: "get into the cabin, find a person and follow her"
    tasks: [[update_object_location, [man, cabin]], [get_object, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I need you to enter the cabin, locate a person who is there, and follow her."}
      - {level: 2, styles: [split, pronoun], text: "Go into the cabin and find a person. Then follow her."}
      - {level: 3, styles: [casual_verb], text: "Pop into the cabin, find a person and tag along after her."}
  - grammar: thesis
    arena: harbour_flat
    original: "reach the cabin, find a person and follow her to the galley"
    tasks: [[update_object_location, [man, cabin]], [get_object, [man, galley]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Once you have reached the cabin, please find a person there and follow her all the way to the galley."}
      - {level: 2, styles: [reorder, contraction, punctuation], text: "Follow a person to the galley; you'll find her in the cabin."}
      - {level: 3, styles: [casual_verb, filler], text: "Get to the cabin, find a person there, then just follow her over to the galley."}
  - grammar: thesis
    arena: harbour_flat
    original: "find a person in the galley and follow her to the cabin"
    tasks: [[update_object_location, [man, galley]], [get_object, [man, cabin]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you kindly locate a person who is in the galley and then follow her to the cabin?"}
      - {level: 2, styles: [reorder], text: "In the galley, find a person and follow her to the cabin."}
      - {level: 3, styles: [question, split], text: "Could you find a person in the galley? Then follow her to the cabin."}
  - grammar: thesis
    arena: harbour_flat
    original: "go to the vestibule, look for a person and follow her to the vestibule"
    tasks: [[update_object_location, [man, vestibule]], [get_object, [man, vestibule]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Your task is to go to the vestibule and look for a person; after that, follow her to the vestibule."}
      - {level: 2, styles: [split], text: "Go to the vestibule. Look for a person there and follow her to the vestibule."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay so head to the vestibule, look for a person, and follow her to the vestibule."}
  - grammar: thesis
    arena: harbour_flat
    original: "find the calling person in the cabin and follow her"
    tasks: [[update_object_location, [man_call, cabin]], [get_object, [man_call]]]
    rewordings:
      - {level: 1, styles: [polite, described], text: "Please find the person who is calling in the cabin and follow her."}
      - {level: 2, styles: [reorder], text: "In the cabin, find the calling person and follow her."}
      - {level: 3, styles: [pronoun, contraction], text: "There's a calling person in the cabin, find her and follow her."}
  - grammar: thesis
    arena: harbour_flat
    original: "look for the calling person in the saloon and follow her to the vestibule"
    tasks: [[update_object_location, [man_call, saloon]], [get_object, [man_call, vestibule]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation, pronoun], text: "Kindly look for the calling person in the saloon; once you have found her, follow her to the vestibule."}
      - {level: 2, styles: [question], text: "Can you look for the calling person in the saloon and follow her to the vestibule?"}
      - {level: 3, styles: [split, casual_verb], text: "Go look for the calling person in the saloon. Follow her to the vestibule."}
  - grammar: thesis
    arena: harbour_flat
    original: "find the calling person in the washroom and answer a question"
    tasks: [[find_person_in_room, [man_call, washroom]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to find the calling person in the washroom and then answer a question."}
      - {level: 2, styles: [reorder], text: "In the washroom, find the calling person and answer a question."}
      - {level: 3, styles: [described, contraction], text: "Find whoever's calling in the washroom and answer a question."}
  - grammar: thesis
    arena: harbour_flat
    original: "reach the vestibule, look for a person and answer a question"
    tasks: [[find_person_in_room, [vestibule]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Upon reaching the vestibule, please look for a person and answer a question."}
      - {level: 2, styles: [split], text: "Get to the vestibule. Look for a person and answer a question."}
      - {level: 3, styles: [question, filler], text: "Hey, can you go to the vestibule, look for a person and answer a question?"}
  - grammar: thesis
    arena: harbour_flat
    original: "find a person in the vestibule and tell your name"
    tasks: [[find_person_in_room, [vestibule]], [wait_for_user_instruction, [your_name]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you please find a person who is in the vestibule and tell them your name?"}
      - {level: 2, styles: [reorder, pronoun], text: "In the vestibule, find a person and tell them your name."}
      - {level: 3, styles: [casual_verb, contraction], text: "Find a person in the vestibule and let 'em know your name."}
  - grammar: thesis
    arena: harbour_flat
    original: "go to the washroom, look for a person and tell what day is tomorrow"
    tasks: [[find_person_in_room, [washroom]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly go to the washroom, look for a person there, and tell them what day is tomorrow."}
      - {level: 2, styles: [question], text: "Could you go to the washroom, look for a person and tell what day is tomorrow?"}
      - {level: 3, styles: [split, filler], text: "Go to the washroom and look for a person. Then, uh, tell what day is tomorrow."}
  - grammar: thesis
    arena: harbour_flat
    original: "reach the washroom, find a person and speak the name of your team"
    tasks: [[find_person_in_room, [washroom]], [wait_for_user_instruction, [the_name_of_your_team]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please make your way to the washroom, find a person who is there, and state the name of your team."}
      - {level: 2, styles: [split], text: "Go to the washroom. Find a person and say the name of your team."}
      - {level: 3, styles: [casual_verb, contraction], text: "Get yourself to the washroom, find a person, and tell 'em the name of your team."}
  - grammar: thesis
    arena: harbour_flat
    original: "get into the vestibule, look for a person and speak what time is it"
    tasks: [[find_person_in_room, [vestibule]], [wait_for_user_instruction, [what_time_is_it]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I would ask you to enter the vestibule and look for a person; then tell them what time is it."}
      - {level: 2, styles: [ellipsis], text: "Look for a person in the vestibule and say what time is it."}
      - {level: 3, styles: [question, casual_verb], text: "Can you pop into the vestibule, look for a person and say what time is it?"}
  - grammar: thesis
    arena: harbour_flat
    original: "go to the saloon, find a person and say the date"
    tasks: [[find_person_in_room, [saloon]], [wait_for_user_instruction, [the_date]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Your job is to go to the saloon, find a person who is there, and tell them the date."}
      - {level: 2, styles: [split], text: "Go to the saloon. Find a person and say the date."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, head into the saloon, find a person and tell them the date."}
  - grammar: thesis
    arena: harbour_flat
    original: "find a person in the cabin and say the day of the month"
    tasks: [[find_person_in_room, [cabin]], [wait_for_user_instruction, [the_day_of_the_month]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please locate a person in the cabin and, having found them, say the day of the month."}
      - {level: 2, styles: [reorder], text: "In the cabin, find a person and say the day of the month."}
      - {level: 3, styles: [question, contraction], text: "Could you find a person in the cabin and tell 'em the day of the month?"}
  - grammar: thesis
    arena: harbour_flat
    original: "find the calling person in the washroom and tell the time"
    tasks: [[find_person_in_room, [man_call, washroom]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, described], text: "I need you to find the person who is calling in the washroom and tell them the time."}
      - {level: 2, styles: [split], text: "Find the calling person in the washroom. Tell the time."}
      - {level: 3, styles: [casual_verb, filler], text: "So, track down the calling person in the washroom and tell the time."}
  - grammar: thesis
    arena: harbour_flat
    original: "take the oatmeal from the locker and take it to me"
    tasks: [[update_object_location, [oatmeal, locker]], [get_object, [oatmeal, locker]], [save_position, [current_loc]], [deliver_in_position, [oatmeal, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you please take the oatmeal from the locker and bring it to me?"}
      - {level: 2, styles: [reorder], text: "From the locker, take the oatmeal and bring it to me."}
      - {level: 3, styles: [casual_verb, contraction, filler], text: "Grab the oatmeal from the locker and bring it over to me, that'd be great."}
  - grammar: thesis
    arena: harbour_flat
    original: "grasp the towel from the navigation console and deliver it to me"
    tasks: [[update_object_location, [towel, navigation_console]], [get_object, [towel, navigation_console]], [save_position, [current_loc]], [deliver_in_position, [towel, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please grasp the towel from the navigation console, then deliver it to me."}
      - {level: 2, styles: [split, casual_verb], text: "Grab the towel from the navigation console. Bring it to me."}
      - {level: 3, styles: [question, casual_verb], text: "Mind getting me the towel from the navigation console?"}
  - grammar: thesis
    arena: harbour_flat
    original: "get the towel from the slop pail and carry it to me"
    tasks: [[update_object_location, [towel, slop_pail]], [get_object, [towel, slop_pail]], [save_position, [current_loc]], [deliver_in_position, [towel, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to get the towel which is on the slop pail and carry it to me."}
      - {level: 2, styles: [reorder], text: "Bring me the towel from the slop pail."}
      - {level: 3, styles: [filler, question, pronoun], text: "Hey, the towel from the slop pail - could you bring it to me?"}
  - grammar: thesis
    arena: harbour_flat
    original: "get the oatmeal from the pantry and deliver it to the vanity"
    tasks: [[update_object_location, [oatmeal, pantry]], [get_object, [oatmeal, pantry]], [put_object_in_location, [vanity, oatmeal]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly retrieve the oatmeal from the pantry; then deliver it to the vanity."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "Take the oatmeal to the vanity - get it from the pantry first."}
      - {level: 3, styles: [casual_verb], text: "Grab the oatmeal off the pantry and drop it at the vanity."}
  - grammar: thesis
    arena: harbour_flat
    original: "get the towel from the vanity and carry it to the slop pail"
    tasks: [[update_object_location, [towel, vanity]], [get_object, [towel, vanity]], [put_object_in_location, [slop_pail, towel]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the towel that is on the vanity and carry it over to the slop pail."}
      - {level: 2, styles: [question], text: "Can you get the towel from the vanity and carry it to the slop pail?"}
      - {level: 3, styles: [ellipsis, pronoun, casual_verb], text: "Towel from the vanity, move it to the slop pail."}
  - grammar: thesis
    arena: harbour_flat
    original: "grasp the towel from the locker and take it to the pantry"
    tasks: [[update_object_location, [towel, locker]], [get_object, [towel, locker]], [put_object_in_location, [pantry, towel]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Would you grasp the towel from the locker and, afterwards, take it to the pantry?"}
      - {level: 2, styles: [split, casual_verb], text: "Grab the towel from the locker. Take it to the pantry."}
      - {level: 3, styles: [reorder, contraction, pronoun], text: "Put the towel on the pantry - you'll get it from the locker."}
  - grammar: thesis
    arena: harbour_flat
    original: "get the towel from the navigation console and carry it to Ingrid in the vestibule"
    tasks: [[update_object_location, [towel, navigation_console]], [get_object, [towel, navigation_console]], [find_person_in_room, [ingrid, vestibule]], [handover_object, [towel]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please get the towel from the navigation console and carry it to Ingrid, who is in the vestibule."}
      - {level: 2, styles: [split, pronoun], text: "Get the towel from the navigation console. Carry it to Ingrid in the vestibule."}
      - {level: 3, styles: [casual_verb, question], text: "Could you grab the towel off the navigation console and bring it to Ingrid in the vestibule?"}
  - grammar: thesis
    arena: harbour_flat
    original: "grasp the oatmeal from the slop pail and take it to Oskar which is in the washroom"
    tasks: [[update_object_location, [oatmeal, slop_pail]], [get_object, [oatmeal, slop_pail]], [find_person_in_room, [oskar, washroom]], [handover_object, [oatmeal]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly grasp the oatmeal from the slop pail and take it to Oskar, who can be found in the washroom."}
      - {level: 2, styles: [ellipsis], text: "Take the oatmeal from the slop pail to Oskar in the washroom."}
      - {level: 3, styles: [casual_verb, split, contraction, pronoun], text: "Grab the oatmeal from the slop pail. Oskar's in the washroom, hand it to him."}
  - grammar: thesis
    arena: harbour_flat
    original: "take the oatmeal from the navigation console and carry it to Marta at the galley"
    tasks: [[update_object_location, [oatmeal, navigation_console]], [get_object, [oatmeal, navigation_console]], [find_person_in_room, [marta, galley]], [handover_object, [oatmeal]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I would ask that you take the oatmeal from the navigation console, then carry it to Marta at the galley."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "Marta at the galley gets the oatmeal from the navigation console; take it to her."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, grab the oatmeal from the navigation console and bring it to Marta at the galley."}
  - grammar: thesis
    arena: harbour_flat
    original: "navigate to the saloon, look for a person and speak your name"
    tasks: [[find_person_in_room, [saloon]], [wait_for_user_instruction, [your_name]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the saloon, look for a person who is there, and tell them your name."}
      - {level: 2, styles: [split], text: "Go to the saloon. Look for a person. Say your name."}
      - {level: 3, styles: [question, contraction], text: "Can you head to the saloon, look for a person and tell 'em your name?"}
  - grammar: thesis
    arena: harbour_flat
    original: "get the towel from the vanity and bring it to the navigation console"
    tasks: [[update_object_location, [towel, vanity]], [get_object, [towel, vanity]], [put_object_in_location, [navigation_console, towel]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please get the towel from the vanity; once you have it, bring it to the navigation console."}
      - {level: 2, styles: [ellipsis], text: "Bring the towel from the vanity to the navigation console."}
      - {level: 3, styles: [casual_verb, filler], text: "Uh, grab the towel from the vanity and bring it over to the navigation console."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the vanity, go to the pantry, and locate Oskar in the bunk."
    tasks: [[go_to_location, [vanity]], [go_to_location, [pantry]], [find_person_in_room, [oskar, bunk]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please go to the vanity first; after that, go to the pantry, and finally locate Oskar in the bunk."}
      - {level: 2, styles: [ellipsis], text: "Go to the vanity, then the pantry, and locate Oskar in the bunk."}
      - {level: 3, styles: [casual_verb, ellipsis, split], text: "Swing by the vanity, then the pantry. After that, find Oskar in the bunk."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "say your team's name, find Marta in the sofa, and navigate to the slop pail."
    tasks: [[wait_for_user_instruction, [your_teams_name]], [find_person_in_room, [marta, sofa]], [go_to_location, [slop_pail]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly state your team's name; then find Marta in the sofa, and finally navigate to the slop pail."}
      - {level: 2, styles: [split], text: "Say your team's name. Find Marta in the sofa. Then go to the slop pail."}
      - {level: 3, styles: [casual_verb, filler], text: "So, tell us your team's name, find Marta on the sofa, and head over to the slop pail."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the pantry, get the compass, and place it on the locker."
    tasks: [[update_object_location, [compass, pantry]], [get_object, [compass, pantry]], [put_object_in_location, [locker, compass]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to go to the pantry, get the compass that is there, and place it on the locker."}
      - {level: 2, styles: [ellipsis], text: "Put the compass from the pantry on the locker."}
      - {level: 3, styles: [casual_verb, pronoun], text: "Head to the pantry, grab the compass and stick it on the locker."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "take the pillowcase from the pantry, give it to me, and pick up the compass from the locker."
    tasks: [[update_object_location, [pillowcase, pantry]], [get_object, [pillowcase, pantry]], [save_position, [current_loc]], [deliver_in_position, [pillowcase, current_loc]], [update_object_location, [compass, locker]], [get_object, [compass, locker]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Would you please take the pillowcase from the pantry and give it to me; after that, pick up the compass from the locker."}
      - {level: 2, styles: [split], text: "Take the pillowcase from the pantry and give it to me. Then pick up the compass from the locker."}
      - {level: 3, styles: [casual_verb, filler], text: "Grab me the pillowcase from the pantry, then pick up the compass from the locker, 'kay?"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the slop pail, grasp the toothpaste, and bring it to me."
    tasks: [[update_object_location, [toothpaste, slop_pail]], [get_object, [toothpaste, slop_pail]], [save_position, [current_loc]], [deliver_in_position, [toothpaste, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you kindly navigate to the slop pail, grasp the toothpaste, and bring it to me?"}
      - {level: 2, styles: [ellipsis, reorder], text: "Bring me the toothpaste from the slop pail."}
      - {level: 3, styles: [casual_verb, filler], text: "Hey, go over to the slop pail, grab the toothpaste and bring it back to me."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "locate Ingrid in the navigation console, grasp the crackers from the locker, give it to me, and answer a question."
    tasks: [[find_person_in_room, [ingrid, navigation_console]], [update_object_location, [crackers, locker]], [get_object, [crackers, locker]], [save_position, [current_loc]], [deliver_in_position, [crackers, current_loc]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "First, please locate Ingrid in the navigation console; then grasp the crackers from the locker and give them to me; finally, answer a question."}
      - {level: 2, styles: [split], text: "Find Ingrid in the navigation console. Take the crackers from the locker and give them to me. Then answer a question."}
      - {level: 3, styles: [casual_verb, contraction, pronoun], text: "Ingrid's at the navigation console, find her, then grab the crackers from the locker, hand 'em over to me and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell what day is today, take the cider from the slop pail, and place it on the slop pail."
    tasks: [[wait_for_user_instruction, [what_day_is_today]], [update_object_location, [cider, slop_pail]], [get_object, [cider, slop_pail]], [put_object_in_location, [slop_pail, cider]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Begin by telling what day is today; then take the cider from the slop pail and place it back on the slop pail."}
      - {level: 2, styles: [question], text: "Can you tell what day is today, then take the cider from the slop pail and put it on the slop pail?"}
      - {level: 3, styles: [split, casual_verb], text: "Say what day is today. Then pick up the cider from the slop pail and put it right back on the slop pail."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "say your team's country, tell what day is today, and look for Marta in the bunk."
    tasks: [[wait_for_user_instruction, [your_teams_country]], [wait_for_user_instruction, [what_day_is_today]], [find_person_in_room, [marta, bunk]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I need you to say your team's country, then tell what day is today, and afterwards look for Marta in the bunk."}
      - {level: 2, styles: [split], text: "Say your team's country. Tell what day is today. Look for Marta in the bunk."}
      - {level: 3, styles: [filler, ellipsis, casual_verb], text: "Okay, tell me your team's country and what day is today, then go find Marta in the bunk."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the navigation console, find Oskar, and answer a question."
    tasks: [[find_person_in_room, [oskar, navigation_console]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please proceed to the navigation console, where you should find Oskar, and then answer a question."}
      - {level: 2, styles: [question], text: "Can you go to the navigation console, find Oskar and answer a question?"}
      - {level: 3, styles: [casual_verb, filler], text: "Head over to the navigation console, find Oskar, answer a question. Easy."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "take the pillowcase from the pantry, hand it to Oskar in the bunk, and locate Marta in the bunk."
    tasks: [[update_object_location, [pillowcase, pantry]], [get_object, [pillowcase, pantry]], [find_person_in_room, [oskar, bunk]], [handover_object, [pillowcase]], [find_person_in_room, [marta, bunk]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly take the pillowcase from the pantry and hand it to Oskar, who is in the bunk; then locate Marta in the bunk."}
      - {level: 2, styles: [split], text: "Take the pillowcase from the pantry and hand it to Oskar in the bunk. Then find Marta in the bunk."}
      - {level: 3, styles: [casual_verb], text: "Grab the pillowcase from the pantry, give it to Oskar in the bunk, and then go find Marta in the bunk."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "grasp the pillowcase from the navigation console, go to the sofa, and hand it to Ingrid."
    tasks: [[update_object_location, [pillowcase, navigation_console]], [get_object, [pillowcase, navigation_console]], [find_person_in_room, [ingrid, sofa]], [handover_object, [pillowcase]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Your task is to grasp the pillowcase from the navigation console, proceed to the sofa, and hand it to Ingrid."}
      - {level: 2, styles: [split, pronoun], text: "Get the pillowcase from the navigation console. Go to the sofa and give it to Ingrid."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "Snag the pillowcase off the navigation console - Ingrid's at the sofa, hand it to her."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the locker, navigate to the slop pail, and go to the locker."
    tasks: [[go_to_location, [locker]], [go_to_location, [slop_pail]], [go_to_location, [locker]]]
    rewordings:
      - {level: 1, styles: [polite, ellipsis, punctuation], text: "Please navigate to the locker, then to the slop pail, and finally return to the locker."}
      - {level: 2, styles: [split], text: "Go to the locker. Then go to the slop pail. Then go to the locker."}
      - {level: 3, styles: [casual_verb, ellipsis, filler], text: "Hop over to the locker, then the slop pail, then back to the locker, okay?"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "grasp the cider from the vanity, pick up the compass from the locker, and place it on the counter."
    tasks: [[update_object_location, [cider, vanity]], [get_object, [cider, vanity]], [update_object_location, [compass, locker]], [get_object, [compass, locker]], [put_object_in_location, [counter, compass]]]
    rewordings:
      - {level: 1, styles: [polite], text: "It would be appreciated if you grasped the cider from the vanity, then picked up the compass from the locker and placed the compass on the counter."}
      - {level: 2, styles: [split, pronoun], text: "Take the cider from the vanity. Pick up the compass from the locker and put it on the counter."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab the cider from the vanity, then the compass from the locker, and set the compass down on the counter."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "find Ingrid in the sofa, navigate to the slop pail, and say what day is tomorrow."
    tasks: [[find_person_in_room, [ingrid, sofa]], [go_to_location, [slop_pail]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly find Ingrid in the sofa; afterwards, navigate to the slop pail and say what day is tomorrow."}
      - {level: 2, styles: [question], text: "Could you find Ingrid in the sofa, go to the slop pail and say what day is tomorrow?"}
      - {level: 3, styles: [split, casual_verb], text: "Find Ingrid on the sofa. Then head to the slop pail and tell what day is tomorrow."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "pick up the cider from the navigation console, get the lemonade from the vanity, and tell the day of the month."
    tasks: [[update_object_location, [cider, navigation_console]], [get_object, [cider, navigation_console]], [update_object_location, [lemonade, vanity]], [get_object, [lemonade, vanity]], [wait_for_user_instruction, [the_day_of_the_month]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please pick up the cider from the navigation console, then get the lemonade from the vanity, and finally tell the day of the month."}
      - {level: 2, styles: [split], text: "Pick up the cider from the navigation console. Get the lemonade from the vanity. Tell the day of the month."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab the cider from the navigation console and the lemonade from the vanity, then tell me the day of the month."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the pantry, grasp the crackers from the locker, and tell something about yourself."
    tasks: [[go_to_location, [pantry]], [update_object_location, [crackers, locker]], [get_object, [crackers, locker]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I would ask you to navigate to the pantry; after that, grasp the crackers from the locker and tell something about yourself."}
      - {level: 2, styles: [question, casual_verb], text: "Can you go to the pantry, grab the crackers from the locker, and tell something about yourself?"}
      - {level: 3, styles: [split, casual_verb, filler], text: "Head to the pantry first. Then grab the crackers from the locker and, you know, tell something about yourself."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "say the time, take the cider from the pantry, and deliver it to Marta in the navigation console."
    tasks: [[wait_for_user_instruction, [the_time]], [update_object_location, [cider, pantry]], [get_object, [cider, pantry]], [find_person_in_room, [marta, navigation_console]], [handover_object, [cider]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please say the time, then take the cider from the pantry and deliver it to Marta, who is in the navigation console."}
      - {level: 2, styles: [split], text: "Say the time. Then take the cider from the pantry to Marta in the navigation console."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "Tell me the time, grab the cider from the pantry, and bring it to Marta - she's at the navigation console."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "locate Ingrid in the navigation console, answer a question, and say a joke."
    tasks: [[find_person_in_room, [ingrid, navigation_console]], [wait_for_user_instruction, [a_question]], [wait_for_user_instruction, [a_joke]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Would you locate Ingrid in the navigation console, answer a question, and then say a joke?"}
      - {level: 2, styles: [split], text: "Find Ingrid in the navigation console and answer a question. Then say a joke."}
      - {level: 3, styles: [question, casual_verb], text: "Can you find Ingrid at the navigation console, answer a question and tell a joke?"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the counter, pick up the comb from the navigation console, deliver it to me, and answer a question."
    tasks: [[go_to_location, [counter]], [update_object_location, [comb, navigation_console]], [get_object, [comb, navigation_console]], [save_position, [current_loc]], [deliver_in_position, [comb, current_loc]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please go to the counter; then pick up the comb from the navigation console, deliver it to me, and answer a question."}
      - {level: 2, styles: [split], text: "Go to the counter. Pick up the comb from the navigation console and bring it to me. Then answer a question."}
      - {level: 3, styles: [casual_verb], text: "Swing by the counter, grab the comb from the navigation console, bring it to me, and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "grasp the crackers from the navigation console, pick up the toothpaste from the locker, give it to Marta in the sofa, and answer a question."
    tasks: [[update_object_location, [crackers, navigation_console]], [get_object, [crackers, navigation_console]], [update_object_location, [toothpaste, locker]], [get_object, [toothpaste, locker]], [find_person_in_room, [marta, sofa]], [handover_object, [toothpaste]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly grasp the crackers from the navigation console, then pick up the toothpaste from the locker and give the toothpaste to Marta in the sofa; finally, answer a question."}
      - {level: 2, styles: [split, pronoun], text: "Take the crackers from the navigation console. Pick up the toothpaste from the locker and give it to Marta in the sofa. Answer a question."}
      - {level: 3, styles: [casual_verb, ellipsis, relative], text: "Grab the crackers off the navigation console, then the toothpaste from the locker, which goes to Marta on the sofa, and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the slop pail, take the lemonade, and deliver it on the vanity."
    tasks: [[update_object_location, [lemonade, slop_pail]], [get_object, [lemonade, slop_pail]], [put_object_in_location, [vanity, lemonade]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to navigate to the slop pail, take the lemonade that is there, and deliver it on the vanity."}
      - {level: 2, styles: [reorder], text: "From the slop pail, take the lemonade and put it on the vanity."}
      - {level: 3, styles: [casual_verb, filler], text: "Uh, go to the slop pail, grab the lemonade and drop it on the vanity."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the locker, say a joke, and look for Marta in the sofa."
    tasks: [[go_to_location, [locker]], [wait_for_user_instruction, [a_joke]], [find_person_in_room, [marta, sofa]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please go to the locker and say a joke there; afterwards, look for Marta in the sofa."}
      - {level: 2, styles: [question], text: "Could you go to the locker, say a joke, and look for Marta in the sofa?"}
      - {level: 3, styles: [casual_verb, split], text: "Head to the locker and crack a joke. Then look for Marta on the sofa."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell something about yourself, say a joke, and tell something about yourself."
    tasks: [[wait_for_user_instruction, [something_about_yourself]], [wait_for_user_instruction, [a_joke]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Your task is to tell something about yourself, then say a joke, and afterwards tell something about yourself once more."}
      - {level: 2, styles: [split], text: "Tell something about yourself. Say a joke. Then tell something about yourself again."}
      - {level: 3, styles: [casual_verb, filler], text: "So, tell something about yourself, crack a joke, and then tell something about yourself again."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "look for Marta in the sofa, grasp the compass from the pantry, deliver it to Oskar in the navigation console, and answer a question."
    tasks: [[find_person_in_room, [marta, sofa]], [update_object_location, [compass, pantry]], [get_object, [compass, pantry]], [find_person_in_room, [oskar, navigation_console]], [handover_object, [compass]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please look for Marta in the sofa; then grasp the compass from the pantry and deliver it to Oskar, who is in the navigation console, and answer a question."}
      - {level: 2, styles: [split], text: "Look for Marta in the sofa. Take the compass from the pantry to Oskar in the navigation console. Then answer a question."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "Find Marta on the sofa, grab the compass from the pantry, give it to Oskar - he's at the navigation console - and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "pick up the toothpaste from the counter, deliver it on the slop pail, and say a joke."
    tasks: [[update_object_location, [toothpaste, counter]], [get_object, [toothpaste, counter]], [put_object_in_location, [slop_pail, toothpaste]], [wait_for_user_instruction, [a_joke]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Would you please pick up the toothpaste from the counter, deliver it on the slop pail, and then say a joke?"}
      - {level: 2, styles: [question], text: "Can you pick up the toothpaste from the counter, put it on the slop pail, and say a joke?"}
      - {level: 3, styles: [casual_verb, split], text: "Grab the toothpaste from the counter and leave it on the slop pail. Then tell a joke."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "say the day of the week, pick up the toothpaste from the slop pail, hand it to Marta in the bunk, and answer a question."
    tasks: [[wait_for_user_instruction, [the_day_of_the_week]], [update_object_location, [toothpaste, slop_pail]], [get_object, [toothpaste, slop_pail]], [find_person_in_room, [marta, bunk]], [handover_object, [toothpaste]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly say the day of the week, then pick up the toothpaste from the slop pail and hand it to Marta, who is in the bunk; finally, answer a question."}
      - {level: 2, styles: [split], text: "Say the day of the week. Pick up the toothpaste from the slop pail and give it to Marta in the bunk. Answer a question."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, tell me the day of the week, grab the toothpaste from the slop pail, hand it to Marta in the bunk and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "get the comb from the navigation console, go to the navigation console, and give it to Oskar."
    tasks: [[update_object_location, [comb, navigation_console]], [get_object, [comb, navigation_console]], [find_person_in_room, [oskar, navigation_console]], [handover_object, [comb]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please get the comb from the navigation console; then go to the navigation console and give it to Oskar."}
      - {level: 2, styles: [split], text: "Get the comb from the navigation console. Go to the navigation console and hand it to Oskar."}
      - {level: 3, styles: [casual_verb, contraction, pronoun], text: "Grab the comb from the navigation console, and Oskar's at the navigation console, so give it to him."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "look for Oskar in the navigation console, locate Marta in the sofa, and find Marta in the navigation console."
    tasks: [[find_person_in_room, [oskar, navigation_console]], [find_person_in_room, [marta, sofa]], [find_person_in_room, [marta, navigation_console]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I need you to look for Oskar in the navigation console, then locate Marta in the sofa, and afterwards find Marta in the navigation console."}
      - {level: 2, styles: [split], text: "Look for Oskar in the navigation console. Find Marta in the sofa. Then find Marta in the navigation console."}
      - {level: 3, styles: [ellipsis, casual_verb], text: "Find Oskar at the navigation console, then Marta on the sofa, then Marta again at the navigation console."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the vanity, take the compass from the counter, and bring it to me."
    tasks: [[go_to_location, [vanity]], [update_object_location, [compass, counter]], [get_object, [compass, counter]], [save_position, [current_loc]], [deliver_in_position, [compass, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please navigate to the vanity, take the compass from the counter, and bring it to me?"}
      - {level: 2, styles: [split], text: "Go to the vanity. Then take the compass from the counter and bring it to me."}
      - {level: 3, styles: [casual_verb, filler], text: "Hey, head to the vanity, then grab me the compass from the counter."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "look for Oskar in the navigation console, go to the slop pail, and locate Ingrid in the bunk."
    tasks: [[find_person_in_room, [oskar, navigation_console]], [go_to_location, [slop_pail]], [find_person_in_room, [ingrid, bunk]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly look for Oskar in the navigation console; then go to the slop pail and locate Ingrid in the bunk."}
      - {level: 2, styles: [question], text: "Can you look for Oskar in the navigation console, go to the slop pail, and find Ingrid in the bunk?"}
      - {level: 3, styles: [casual_verb, split], text: "Find Oskar at the navigation console. Swing by the slop pail, then find Ingrid in the bunk."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell a joke, grasp the lemonade from the counter, and hand it to Oskar in the navigation console."
    tasks: [[wait_for_user_instruction, [a_joke]], [update_object_location, [lemonade, counter]], [get_object, [lemonade, counter]], [find_person_in_room, [oskar, navigation_console]], [handover_object, [lemonade]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please tell a joke, then grasp the lemonade from the counter and hand it to Oskar, who is in the navigation console."}
      - {level: 2, styles: [split], text: "Tell a joke. Then take the lemonade from the counter and give it to Oskar in the navigation console."}
      - {level: 3, styles: [casual_verb, filler], text: "Crack a joke, then grab the lemonade off the counter and hand it to Oskar at the navigation console."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "answer the quiz of the person pointing to the right in the galley"
    structure: answerToGestPrsInRoom
    tasks: [[find_person_in_room, [man, galley, pointing_right]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please answer the quiz of the person who is pointing to the right in the galley."}
      - {level: 2, styles: [reorder], text: "In the galley, answer the quiz of the person pointing to the right."}
      - {level: 3, styles: [described, pronoun, contraction, punctuation], text: "There's someone pointing to the right in the galley - answer their quiz."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "bring me an oatmeal from the slop pail"
    structure: bringMeObjFromPlcmt
    tasks: [[update_object_location, [oatmeal, slop_pail]], [get_object, [oatmeal, slop_pail]], [save_position, [current_loc]], [deliver_in_position, [oatmeal, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to bring me an oatmeal from the slop pail?"}
      - {level: 2, styles: [reorder], text: "From the slop pail, bring me an oatmeal."}
      - {level: 3, styles: [casual_verb], text: "Grab me an oatmeal off the slop pail."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me how many people in the saloon are wearing red sweaters"
    structure: countClothPrsInRoom
    tasks: [[count_people, [saloon, red, sweater]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me how many people in the saloon are wearing red sweaters?"}
      - {level: 2, styles: [reorder, question, split], text: "How many people are wearing red sweaters in the saloon? Tell me."}
      - {level: 3, styles: [casual_verb, filler], text: "Count the people in the saloon who've got red sweaters on and let me know, yeah?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me how many grooming items there are on the navigation console"
    structure: countObjOnPlcmt
    tasks: [[count_objects, [grooming, navigation_console]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be able to tell me how many grooming items there are on the navigation console?"}
      - {level: 2, styles: [casual_verb], text: "Count the grooming items on the navigation console and tell me how many there are."}
      - {level: 3, styles: [casual_verb, filler], text: "Hey, check how many grooming items there are on the navigation console and tell me."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me how many sitting persons are in the cabin"
    structure: countPrsInRoom
    tasks: [[count_people, [cabin, sitting]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly report to me the number of persons in the cabin who are sitting."}
      - {level: 2, styles: [question], text: "How many sitting persons are there in the cabin?"}
      - {level: 3, styles: [casual_verb], text: "Go count the sitting persons in the cabin and tell me what you get."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "follow marta from the counter to the washroom"
    structure: followNameFromBeacToRoom
    tasks: [[find_person_in_room, [marta, counter]], [follow_person, [marta, washroom]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please follow Marta, starting from the counter and going all the way to the washroom."}
      - {level: 2, styles: [split, pronoun], text: "Marta is at the counter. Follow her to the washroom."}
      - {level: 3, styles: [casual_verb], text: "Tag along with Marta from the counter to the washroom."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "follow the person raising their left arm at the navigation console"
    structure: followPrsAtLoc
    tasks: [[find_person_in_room, [man, navigation_console, raising_left_arm]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Your task is to follow the person who is raising their left arm at the navigation console."}
      - {level: 2, styles: [reorder], text: "At the navigation console, follow the person raising their left arm."}
      - {level: 3, styles: [question, split, contraction, pronoun], text: "See the person raising their left arm at the navigation console? Follow 'em."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "take the person wearing a gray jacket from the navigation console to the vanity"
    structure: guideClothPrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, navigation_console, gray, jacket]], [guide_person, [man, vanity]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you please escort the person who is wearing a gray jacket from the navigation console to the vanity?"}
      - {level: 2, styles: [split, pronoun, contraction], text: "There's a person wearing a gray jacket at the navigation console. Take them to the vanity."}
      - {level: 3, styles: [casual_verb], text: "Walk the person wearing a gray jacket over from the navigation console to the vanity."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "escort ingrid from the navigation console to the washroom"
    structure: guideNameFromBeacToBeac
    tasks: [[find_person_in_room, [ingrid, navigation_console]], [guide_person, [ingrid, washroom]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly accompany Ingrid from the navigation console to the washroom."}
      - {level: 2, styles: [reorder], text: "From the navigation console, escort Ingrid to the washroom."}
      - {level: 3, styles: [casual_verb, split, pronoun, contraction], text: "Ingrid's at the navigation console. Walk her to the washroom."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "escort the sitting person from the vanity to the washroom"
    structure: guidePrsFromBeacToBeac
    tasks: [[find_person_in_room, [man, vanity, sitting]], [guide_person, [man, washroom]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "I need you to escort the person who is sitting at the vanity to the washroom."}
      - {level: 2, styles: [question], text: "Can you guide the sitting person from the vanity to the washroom?"}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, walk the sitting person from the vanity over to the washroom."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet oskar at the pantry then look for them in the washroom"
    structure: meetNameAtLocThenFindInRm
    tasks: [[meet_person, [oskar, pantry]], [find_person_in_room, [oskar, washroom]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation, pronoun], text: "Please meet Oskar at the pantry; afterwards, look for him in the washroom."}
      - {level: 2, styles: [split], text: "Meet Oskar at the pantry. Then look for him in the washroom."}
      - {level: 3, styles: [casual_verb, pronoun], text: "Go meet Oskar at the pantry, then go find him again in the washroom."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell what day is tomorrow to the person raising their left arm in the saloon"
    structure: talkInfoToGestPrsInRoom
    tasks: [[find_person_in_room, [man, saloon, raising_left_arm]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "It would be appreciated if you told the person who is raising their left arm in the saloon what day is tomorrow."}
      - {level: 2, styles: [reorder], text: "In the saloon, tell the person raising their left arm what day is tomorrow."}
      - {level: 3, styles: [described, question, pronoun, contraction], text: "Someone's raising their left arm in the saloon - can you tell them what day is tomorrow?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me what is the heaviest linen on the navigation console"
    structure: tellCatPropOnPlcmt
    tasks: [[tell_extreme_object, [heaviest, navigation_console, linens]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me what is the heaviest linen on the navigation console?"}
      - {level: 2, styles: [reorder, question], text: "On the navigation console, which linen is the heaviest?"}
      - {level: 3, styles: [casual_verb, filler, contraction], text: "Hey, check the navigation console and tell me what's the heaviest linen there."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me what is the lightest object on the counter"
    structure: tellObjPropOnPlcmt
    tasks: [[tell_extreme_object, [lightest, counter]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly tell me what the lightest object is that sits on the counter."}
      - {level: 2, styles: [question], text: "What is the lightest object on the counter?"}
      - {level: 3, styles: [split, question, contraction], text: "Look at the counter. What's the lightest object there?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell the gesture of the person at the locker to the person at the pantry"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [[tell_person_info, [gesture, locker, pantry]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please find out the gesture of the person at the locker, and then tell it to the person at the pantry."}
      - {level: 2, styles: [reorder], text: "Tell the person at the pantry the gesture of the person at the locker."}
      - {level: 3, styles: [casual_verb, split, described], text: "Check what gesture the person at the locker is making. Then tell the person at the pantry."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me the pose of the person at the counter"
    structure: tellPrsInfoInLoc
    tasks: [[tell_person_info, [pose, counter]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly tell me the pose of the person at the counter?"}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "The person at the counter - tell me their pose."}
      - {level: 3, styles: [question, contraction], text: "What's the pose of the person at the counter?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the cabin then look for a provision and grasp it and give it to me"
    structure: goToLoc+findObj+takeObj+deliverObjToMe
    tasks: [[update_object_location, [provisions, cabin]], [get_object, [provisions, cabin]], [save_position, [current_loc]], [deliver_in_position, [provisions, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please navigate to the cabin; once there, look for a provision, grasp it, and give it to me."}
      - {level: 2, styles: [split], text: "Go to the cabin. Find a provision, pick it up and give it to me."}
      - {level: 3, styles: [casual_verb, filler], text: "So, head into the cabin, find a provision and bring it back to me."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the locker then locate an instrument and grasp it and bring it to oskar in the vestibule"
    structure: goToLoc+findObj+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [instruments, locker]], [get_object, [instruments, locker]], [find_person_in_room, [oskar, vestibule]], [handover_object, [instruments]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to go to the locker, locate an instrument there and grasp it, then bring it to Oskar, who is in the vestibule."}
      - {level: 2, styles: [ellipsis], text: "Find an instrument at the locker, pick it up and bring it to Oskar in the vestibule."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "Swing by the locker, grab an instrument and take it to Oskar - he's in the vestibule."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the bunk then look for a toothpaste and fetch it and deliver it to the lying person in the vestibule"
    structure: goToLoc+findObj+takeObj+deliverObjToPrsInRoom
    tasks: [[update_object_location, [toothpaste, bunk]], [get_object, [toothpaste, bunk]], [find_person_in_room, [man, vestibule, lying]], [handover_object, [toothpaste]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the bunk, look for a toothpaste, fetch it, and deliver it to the person who is lying in the vestibule."}
      - {level: 2, styles: [reorder, split], text: "At the bunk, look for a toothpaste. Then take it to the lying person in the vestibule."}
      - {level: 3, styles: [casual_verb, described, contraction], text: "Head to the bunk, grab a toothpaste and bring it to whoever's lying in the vestibule."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the counter then locate a towel and fetch it and place it on the pantry"
    structure: goToLoc+findObj+takeObj+placeObjOnPlcmt
    tasks: [[update_object_location, [towel, counter]], [get_object, [towel, counter]], [put_object_in_location, [pantry, towel]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Would you navigate to the counter, locate a towel there, fetch it, and then place it on the pantry?"}
      - {level: 2, styles: [question], text: "Can you go to the counter, find a towel, and put it on the pantry?"}
      - {level: 3, styles: [casual_verb, split], text: "Go over to the counter and grab a towel. Stick it on the pantry."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the vanity then look for a linen and fetch it and throw it in the trash"
    structure: goToLoc+findObj+takeObj+putObjInTrash
    tasks: [[update_object_location, [linens, vanity]], [get_object, [linens, vanity]], [put_object_in_location, [slop_pail, linens]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly go to the vanity and look for a linen; once you have fetched it, throw it in the trash."}
      - {level: 2, styles: [split], text: "Go to the vanity. Look for a linen, pick it up, and throw it in the trash."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, hit the vanity, find a linen and toss it in the trash."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the saloon then locate the person raising their left arm and answer a quiz"
    structure: goToLoc+findPrs+answerQuestion
    tasks: [[find_person_in_room, [man, saloon, raising_left_arm]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Your task is to navigate to the saloon, locate the person who is raising their left arm, and answer a quiz."}
      - {level: 2, styles: [ellipsis], text: "Find the person raising their left arm in the saloon and answer a quiz."}
      - {level: 3, styles: [question, casual_verb], text: "Could you pop over to the saloon, find the person raising their left arm and answer a quiz?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the locker then look for the standing person and follow them"
    structure: goToLoc+findPrs+followPrs
    tasks: [[find_person_in_room, [man, locker, standing]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please go to the locker; there, look for the standing person and follow them."}
      - {level: 2, styles: [reorder], text: "At the locker, look for the standing person and follow them."}
      - {level: 3, styles: [described, casual_verb, contraction], text: "Head to the locker, find whoever's standing there, and follow 'em."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the slop pail then find the sitting person and follow them to the saloon"
    structure: goToLoc+findPrs+followPrsToRoom
    tasks: [[find_person_in_room, [man, slop_pail, sitting]], [follow_person, [man, saloon]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I need you to navigate to the slop pail, find the person who is sitting there, and follow them to the saloon."}
      - {level: 2, styles: [split], text: "Go to the slop pail and find the sitting person. Follow them to the saloon."}
      - {level: 3, styles: [casual_verb, filler], text: "Uh, go over to the slop pail, find the sitting person and tag along with them to the saloon."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the cabin then find the person raising their right arm and guide them to the counter"
    structure: goToLoc+findPrs+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, cabin, raising_right_arm]], [guide_person, [man, counter]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly go to the cabin and find the person raising their right arm; then guide them to the counter."}
      - {level: 2, styles: [question], text: "Can you go to the cabin, find the person raising their right arm and guide them to the counter?"}
      - {level: 3, styles: [casual_verb, split], text: "Go to the cabin. Find the person raising their right arm and walk them over to the counter."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the pantry then find the lying person and tell something about yourself"
    structure: goToLoc+findPrs+talkInfo
    tasks: [[find_person_in_room, [man, pantry, lying]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the pantry, find the person who is lying there, and tell something about yourself."}
      - {level: 2, styles: [split], text: "Go to the pantry. Find the lying person and tell something about yourself."}
      - {level: 3, styles: [casual_verb, contraction], text: "Head to the pantry, find the lying person, and tell 'em something about yourself."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the sofa then meet ingrid and answer a question"
    structure: goToLoc+meetName+answerQuestion
    tasks: [[meet_person, [ingrid, sofa]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I would ask you to go to the sofa and meet Ingrid there; afterwards, answer a question."}
      - {level: 2, styles: [reorder], text: "At the sofa, meet Ingrid and answer a question."}
      - {level: 3, styles: [casual_verb, filler], text: "Swing by the sofa, meet Ingrid and answer a question, okay?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the bunk then meet oskar and follow them"
    structure: goToLoc+meetName+followPrs
    tasks: [[meet_person, [oskar, bunk]], [follow_person, [oskar]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please proceed to the bunk, where you will meet Oskar, and then follow him."}
      - {level: 2, styles: [split, pronoun], text: "Go to the bunk and meet Oskar. Follow him."}
      - {level: 3, styles: [casual_verb, reorder, pronoun], text: "Go meet Oskar at the bunk and tag along after him."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the galley then meet marta and guide them to the navigation console"
    structure: goToLoc+meetName+guidePrsToBeacon
    tasks: [[meet_person, [marta, galley]], [guide_person, [marta, navigation_console]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "It would be appreciated if you navigated to the galley, met Marta, and then guided her to the navigation console."}
      - {level: 2, styles: [question], text: "Can you go to the galley, meet Marta, and guide her to the navigation console?"}
      - {level: 3, styles: [casual_verb, split], text: "Head over to the galley and meet Marta. Walk her to the navigation console."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the saloon then meet ingrid and say what day is today"
    structure: goToLoc+meetName+talkInfo
    tasks: [[meet_person, [ingrid, saloon]], [wait_for_user_instruction, [what_day_is_today]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly navigate to the saloon, where you will meet Ingrid, and say what day is today."}
      - {level: 2, styles: [split], text: "Go to the saloon and meet Ingrid. Then say what day is today."}
      - {level: 3, styles: [casual_verb, filler, pronoun], text: "Pop into the saloon, meet Ingrid, and tell her what day is today. That's it."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the vestibule then meet marta and follow them to the vanity"
    structure: goToLoc+meetName+followPrsToRoom
    tasks: [[meet_person, [marta, vestibule]], [follow_person, [marta, vanity]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation, pronoun], text: "Please navigate to the vestibule and meet Marta; once you have met her, follow her to the vanity."}
      - {level: 2, styles: [reorder], text: "In the vestibule, meet Marta and follow her to the vanity."}
      - {level: 3, styles: [casual_verb, filler, reorder], text: "Okay, go meet Marta in the vestibule and follow her over to the vanity."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "take an oatmeal from the counter and bring it to me"
    structure: takeObjFromPlcmt+deliverObjToMe
    tasks: [[update_object_location, [oatmeal, counter]], [get_object, [oatmeal, counter]], [save_position, [current_loc]], [deliver_in_position, [oatmeal, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please take an oatmeal from the counter and bring it to me?"}
      - {level: 2, styles: [reorder, ellipsis], text: "Bring me an oatmeal from the counter."}
      - {level: 3, styles: [casual_verb, filler], text: "Hey, grab an oatmeal off the counter and bring it over to me."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "take a grooming item from the counter and deliver it to oskar in the cabin"
    structure: takeObjFromPlcmt+deliverObjToNameAtBeac
    tasks: [[update_object_location, [grooming, counter]], [get_object, [grooming, counter]], [find_person_in_room, [oskar, cabin]], [handover_object, [grooming]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to take a grooming item from the counter and deliver it to Oskar, who is in the cabin."}
      - {level: 2, styles: [split], text: "Take a grooming item from the counter. Give it to Oskar in the cabin."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "Grab a grooming item off the counter - Oskar's in the cabin, hand it to him."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "grasp a beverage from the vanity and bring it to the person raising their right arm in the cabin"
    structure: takeObjFromPlcmt+deliverObjToPrsInRoom
    tasks: [[update_object_location, [beverages, vanity]], [get_object, [beverages, vanity]], [find_person_in_room, [man, cabin, raising_right_arm]], [handover_object, [beverages]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please grasp a beverage from the vanity and bring it to the person who is raising their right arm in the cabin."}
      - {level: 2, styles: [reorder], text: "Bring the person raising their right arm in the cabin a beverage from the vanity."}
      - {level: 3, styles: [described, contraction], text: "Pick up a beverage off the vanity and take it to whoever's raising their right arm in the cabin."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "get an oatmeal from the slop pail and place it on the navigation console"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [[update_object_location, [oatmeal, slop_pail]], [get_object, [oatmeal, slop_pail]], [put_object_in_location, [navigation_console, oatmeal]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly get an oatmeal from the slop pail and, after that, place it on the navigation console."}
      - {level: 2, styles: [reorder, ellipsis], text: "Put an oatmeal from the slop pail on the navigation console."}
      - {level: 3, styles: [casual_verb, question], text: "Can you grab an oatmeal off the slop pail and stick it on the navigation console?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "fetch a lemonade from the locker and throw it in the trash"
    structure: takeObjFromPlcmt+putObjInTrash
    tasks: [[update_object_location, [lemonade, locker]], [get_object, [lemonade, locker]], [put_object_in_location, [slop_pail, lemonade]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please fetch a lemonade that is in the locker and throw it in the trash."}
      - {level: 2, styles: [split], text: "Get a lemonade from the locker. Throw it in the trash."}
      - {level: 3, styles: [casual_verb], text: "Grab a lemonade out of the locker and chuck it in the trash."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "locate a person raising their right arm in the vestibule and answer a question"
    structure: findPrsInRoom+answerQuestion
    tasks: [[find_person_in_room, [man, vestibule, raising_right_arm]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Your task is to locate a person who is raising their right arm in the vestibule and answer a question."}
      - {level: 2, styles: [reorder], text: "In the vestibule, find a person raising their right arm and answer a question."}
      - {level: 3, styles: [described, split, pronoun], text: "Someone in the vestibule is raising their right arm. Find them and answer a question."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "look for a waving person in the washroom and follow them"
    structure: findPrsInRoom+followPrs
    tasks: [[find_person_in_room, [man, washroom, waving]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Would you look for a person who is waving in the washroom and follow them?"}
      - {level: 2, styles: [question], text: "Can you look for a waving person in the washroom and follow them?"}
      - {level: 3, styles: [casual_verb, contraction], text: "Find a waving person in the washroom and stick with 'em."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "find a person pointing to the left in the cabin and follow them to the sofa"
    structure: findPrsInRoom+followPrsToRoom
    tasks: [[find_person_in_room, [man, cabin, pointing_left]], [follow_person, [man, sofa]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please find a person pointing to the left in the cabin; then follow them to the sofa."}
      - {level: 2, styles: [split], text: "Find a person pointing to the left in the cabin. Follow them to the sofa."}
      - {level: 3, styles: [reorder, contraction, pronoun, punctuation], text: "Follow a person pointing to the left over to the sofa - they're in the cabin."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "locate a lying person in the galley and take them to the navigation console"
    structure: findPrsInRoom+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, galley, lying]], [guide_person, [man, navigation_console]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I need you to locate a person who is lying in the galley and take them to the navigation console."}
      - {level: 2, styles: [reorder], text: "In the galley, find a lying person and take them to the navigation console."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, find a lying person in the galley and walk them to the navigation console."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "find a waving person in the vestibule and say your teams affiliation"
    structure: findPrsInRoom+talkInfo
    tasks: [[find_person_in_room, [man, vestibule, waving]], [wait_for_user_instruction, [your_teams_affiliation]]]
    rewordings:
      - {level: 1, styles: [polite, relative, described], text: "Kindly find a person who is waving in the vestibule and say your teams affiliation to them."}
      - {level: 2, styles: [split], text: "Find a waving person in the vestibule. Say your teams affiliation."}
      - {level: 3, styles: [question, casual_verb, contraction], text: "Can you find a waving person in the vestibule and tell 'em your teams affiliation?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "look for an instrument in the washroom then fetch it and give it to me"
    structure: findObjInRoom+takeObj+deliverObjToMe
    tasks: [[update_object_location, [instruments, washroom]], [get_object, [instruments, washroom]], [save_position, [current_loc]], [deliver_in_position, [instruments, current_loc]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please look for an instrument in the washroom; once you have found it, fetch it and give it to me."}
      - {level: 2, styles: [reorder], text: "In the washroom, look for an instrument and bring it to me."}
      - {level: 3, styles: [casual_verb, contraction, question], text: "Dig up an instrument in the washroom and bring it to me, would ya?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "locate a compass in the washroom then get it and deliver it to marta in the saloon"
    structure: findObjInRoom+takeObj+deliverObjToNameAtBeac
    tasks: [[update_object_location, [compass, washroom]], [get_object, [compass, washroom]], [find_person_in_room, [marta, saloon]], [handover_object, [compass]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you please locate a compass in the washroom, get it, and deliver it to Marta, who is in the saloon?"}
      - {level: 2, styles: [split], text: "Find a compass in the washroom. Take it to Marta in the saloon."}
      - {level: 3, styles: [casual_verb], text: "Go get a compass from the washroom and hand it to Marta in the saloon."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "look for a comb in the cabin then grasp it and bring it to the waving person in the washroom"
    structure: findObjInRoom+takeObj+deliverObjToPrsInRoom
    tasks: [[update_object_location, [comb, cabin]], [get_object, [comb, cabin]], [find_person_in_room, [man, washroom, waving]], [handover_object, [comb]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "It would be appreciated if you looked for a comb in the cabin, grasped it, and brought it to the person who is waving in the washroom."}
      - {level: 2, styles: [question], text: "Can you find a comb in the cabin and bring it to the waving person in the washroom?"}
      - {level: 3, styles: [casual_verb, split], text: "Find a comb in the cabin. Grab it and take it to the waving person in the washroom."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "look for a linen in the washroom then fetch it and put it on the locker"
    structure: findObjInRoom+takeObj+placeObjOnPlcmt
    tasks: [[update_object_location, [linens, washroom]], [get_object, [linens, washroom]], [put_object_in_location, [locker, linens]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please look for a linen in the washroom, fetch it, and put it on the locker."}
      - {level: 2, styles: [reorder, punctuation, pronoun], text: "Put a linen from the washroom on the locker - look for one there first."}
      - {level: 3, styles: [casual_verb, filler], text: "So, find a linen in the washroom and stick it on the locker."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "find a provision in the saloon then grasp it and throw it in the trash"
    structure: findObjInRoom+takeObj+putObjInTrash
    tasks: [[update_object_location, [provisions, saloon]], [get_object, [provisions, saloon]], [put_object_in_location, [slop_pail, provisions]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly find a provision that is in the saloon, grasp it, and throw it in the trash."}
      - {level: 2, styles: [split], text: "Find a provision in the saloon. Pick it up and throw it in the trash."}
      - {level: 3, styles: [casual_verb, contraction, pronoun, punctuation], text: "There's a provision in the saloon somewhere - grab it and toss it in the trash."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet marta in the cabin and answer a quiz"
    structure: meetPrsAtBeac+answerQuestion
    tasks: [[meet_person, [marta, cabin]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please meet Marta in the cabin and, once you have done so, answer a quiz."}
      - {level: 2, styles: [reorder], text: "In the cabin, meet Marta and answer a quiz."}
      - {level: 3, styles: [split, casual_verb], text: "Go meet Marta in the cabin. Then answer a quiz."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet oskar in the washroom and follow them"
    structure: meetPrsAtBeac+followPrs
    tasks: [[meet_person, [oskar, washroom]], [follow_person, [oskar]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would ask you to meet Oskar, who is in the washroom, and then follow him."}
      - {level: 2, styles: [question], text: "Can you meet Oskar in the washroom and follow him?"}
      - {level: 3, styles: [casual_verb], text: "Meet up with Oskar in the washroom and tag along after him."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet marta in the washroom and follow them to the locker"
    structure: meetPrsAtBeac+followPrsToRoom
    tasks: [[meet_person, [marta, washroom]], [follow_person, [marta, locker]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please meet Marta in the washroom; afterwards, follow her to the locker."}
      - {level: 2, styles: [split], text: "Meet Marta in the washroom. Follow her to the locker."}
      - {level: 3, styles: [reorder, pronoun], text: "Follow Marta to the locker after you meet her in the washroom."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet oskar in the washroom and lead them to the slop pail"
    structure: meetPrsAtBeac+guidePrsToBeacon
    tasks: [[meet_person, [oskar, washroom]], [guide_person, [oskar, slop_pail]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you kindly meet Oskar, who is in the washroom, and lead him to the slop pail?"}
      - {level: 2, styles: [reorder], text: "In the washroom, meet Oskar and take him to the slop pail."}
      - {level: 3, styles: [casual_verb, filler], text: "Okay, meet Oskar in the washroom and walk him over to the slop pail."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet oskar in the washroom and tell something about yourself"
    structure: meetPrsAtBeac+talkInfo
    tasks: [[meet_person, [oskar, washroom]], [wait_for_user_instruction, [something_about_yourself]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Your task is to meet Oskar in the washroom and then tell something about yourself."}
      - {level: 2, styles: [split, pronoun], text: "Meet Oskar in the washroom. Tell him something about yourself."}
      - {level: 3, styles: [question, contraction, casual_verb], text: "Could ya go meet Oskar in the washroom and tell him something about yourself?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "greet the person wearing a black t shirt in the saloon and answer a quiz"
    structure: greetClothDscInRm+answerQuestion
    tasks: [[find_person_in_room, [man, saloon, black, t_shirt]], [greet_person, [man]], [wait_for_user_instruction, [quiz]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please greet the person who is wearing a black t shirt in the saloon and answer a quiz."}
      - {level: 2, styles: [reorder], text: "In the saloon, greet the person wearing a black t shirt and answer a quiz."}
      - {level: 3, styles: [casual_verb, filler], text: "Say hi to the person wearing a black t shirt in the saloon, then answer a quiz, okay?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "greet the person wearing a white shirt in the cabin and follow them"
    structure: greetClothDscInRm+followPrs
    tasks: [[find_person_in_room, [man, cabin, white, shirt]], [greet_person, [man]], [follow_person, [man]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly greet the person wearing a white shirt in the cabin; after that, follow them."}
      - {level: 2, styles: [question], text: "Can you greet the person wearing a white shirt in the cabin and follow them?"}
      - {level: 3, styles: [casual_verb, described, contraction], text: "Say hello to whoever's wearing a white shirt in the cabin and tag along with 'em."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "salute the person wearing a white t shirt in the galley and follow them to the locker"
    structure: greetClothDscInRm+followPrsToRoom
    tasks: [[find_person_in_room, [man, galley, white, t_shirt]], [greet_person, [man]], [follow_person, [man, locker]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to salute the person who is wearing a white t shirt in the galley and follow them to the locker."}
      - {level: 2, styles: [split], text: "Salute the person wearing a white t shirt in the galley. Then follow them to the locker."}
      - {level: 3, styles: [casual_verb, filler], text: "So, wave hi to the person wearing a white t shirt in the galley and follow them to the locker."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "salute the person wearing a yellow blouse in the cabin and guide them to the washroom"
    structure: greetClothDscInRm+guidePrsToBeacon
    tasks: [[find_person_in_room, [man, cabin, yellow, blouse]], [greet_person, [man]], [guide_person, [man, washroom]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please salute the person wearing a yellow blouse in the cabin, and then guide them to the washroom."}
      - {level: 2, styles: [reorder], text: "In the cabin, greet the person wearing a yellow blouse and guide them to the washroom."}
      - {level: 3, styles: [casual_verb, contraction, relative], text: "Say hi to the person in the cabin who's wearing a yellow blouse and walk 'em to the washroom."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "salute the person wearing a blue coat in the washroom and say the time"
    structure: greetClothDscInRm+talkInfo
    tasks: [[find_person_in_room, [man, washroom, blue, coat]], [greet_person, [man]], [wait_for_user_instruction, [the_time]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Would you please salute the person who is wearing a blue coat in the washroom and say the time?"}
      - {level: 2, styles: [split], text: "Greet the person wearing a blue coat in the washroom. Then say the time."}
      - {level: 3, styles: [casual_verb, question], text: "Can you say hello to the person wearing a blue coat in the washroom and tell them the time?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "introduce yourself to oskar in the cabin and answer a question"
    structure: greetNameInRm+answerQuestion
    tasks: [[find_person_in_room, [oskar, cabin]], [greet_person, [oskar]], [wait_for_user_instruction, [a_question]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly introduce yourself to Oskar, who is in the cabin, and answer a question."}
      - {level: 2, styles: [reorder], text: "In the cabin, introduce yourself to Oskar and answer a question."}
      - {level: 3, styles: [casual_verb, filler], text: "Hey, go introduce yourself to Oskar in the cabin, then answer a question."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "introduce yourself to ingrid in the galley and follow them"
    structure: greetNameInRm+followPrs
    tasks: [[find_person_in_room, [ingrid, galley]], [greet_person, [ingrid]], [follow_person, [ingrid]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation, pronoun], text: "Please introduce yourself to Ingrid in the galley; once you have done so, follow her."}
      - {level: 2, styles: [split], text: "Introduce yourself to Ingrid in the galley. Then follow her."}
      - {level: 3, styles: [casual_verb, question, pronoun], text: "Could you say hi to Ingrid in the galley and follow her around?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "greet oskar in the saloon and follow them to the sofa"
    structure: greetNameInRm+followPrsToRoom
    tasks: [[find_person_in_room, [oskar, saloon]], [greet_person, [oskar]], [follow_person, [oskar, sofa]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "It would be appreciated if you greeted Oskar, who is in the saloon, and followed him to the sofa."}
      - {level: 2, styles: [question], text: "Can you greet Oskar in the saloon and follow him to the sofa?"}
      - {level: 3, styles: [casual_verb, split], text: "Say hello to Oskar in the saloon. Follow him to the sofa."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "introduce yourself to marta in the cabin and take them to the counter"
    structure: greetNameInRm+guidePrsToBeacon
    tasks: [[find_person_in_room, [marta, cabin]], [greet_person, [marta]], [guide_person, [marta, counter]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please introduce yourself to Marta in the cabin, and then take her to the counter."}
      - {level: 2, styles: [reorder], text: "In the cabin, introduce yourself to Marta and take her to the counter."}
      - {level: 3, styles: [casual_verb], text: "Go say hi to Marta in the cabin, then walk her over to the counter."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "say hello to oskar in the cabin and say what day is tomorrow"
    structure: greetNameInRm+talkInfo
    tasks: [[find_person_in_room, [oskar, cabin]], [greet_person, [oskar]], [wait_for_user_instruction, [what_day_is_tomorrow]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I need you to say hello to Oskar, who is in the cabin, and tell him what day is tomorrow."}
      - {level: 2, styles: [split, pronoun], text: "Say hello to Oskar in the cabin. Tell him what day is tomorrow."}
      - {level: 3, styles: [casual_verb, filler], text: "Hey, greet Oskar in the cabin and let him know what day is tomorrow."}
