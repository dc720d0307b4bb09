# Second held-out set: hand-written rewordings of generated commands (the thesis grammar,
# 2016 Category I, the 2024-2026 set) in the harbour_flat arena, with the task list of the
# command each rewords. Levels follow the 2026 rule: 1 the most formal or complex, 3 the
# simplest and most natural. The rewordings were written without looking at the interpreter
# so that the set can estimate how well it generalises; do not tune the interpreter to it.
items:
  - grammar: thesis
    arena: harbour_flat
    original: "find a person in the galley and tell your name"
    tasks: [["find_person_in_room", ["galley"]], ["wait_for_user_instruction", ["your_name"]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Would you kindly locate a person who is in the galley and then tell your name to them?"}
      - {level: 3, styles: [casual_verb, contraction], text: "Go find a person in the galley and tell 'em your name."}
  - grammar: thesis
    arena: harbour_flat
    original: "get into the washroom and find the oatmeal"
    tasks: [["update_object_location", ["oatmeal", "washroom"]], ["get_object", ["oatmeal", "washroom"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please proceed into the washroom, where you should find the oatmeal."}
      - {level: 3, styles: [filler, casual_verb], text: "um, head into the washroom and search for the oatmeal"}
  - grammar: thesis
    arena: harbour_flat
    original: "grasp the oatmeal from the locker and take it to Oskar at the galley"
    tasks: [["update_object_location", ["oatmeal", "locker"]], ["get_object", ["oatmeal", "locker"]], ["find_person_in_room", ["oskar", "galley"]], ["handover_object", ["oatmeal"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to grasp the oatmeal from the locker and subsequently take it to Oskar, who is at the galley."}
      - {level: 3, styles: [casual_verb, split], text: "Grab the oatmeal off the locker. Take it to Oskar at the galley."}
  - grammar: thesis
    arena: harbour_flat
    original: "reach the saloon, look for a person and follow her"
    tasks: [["update_object_location", ["man", "saloon"]], ["get_object", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly make your way to the saloon, look for a person there, and follow her."}
      - {level: 3, styles: [filler, casual_verb], text: "Okay so, head over to the saloon, look for a person, then follow her."}
  - grammar: thesis
    arena: harbour_flat
    original: "navigate to the galley, look for a person and answer a question"
    tasks: [["find_person_in_room", ["galley"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please navigate to the galley, look for a person there, and answer a question?"}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Head to the galley, find a person, answer a question."}
  - grammar: thesis
    arena: harbour_flat
    original: "take the oatmeal from the locker and deliver it to me"
    tasks: [["update_object_location", ["oatmeal", "locker"]], ["get_object", ["oatmeal", "locker"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["oatmeal", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would appreciate it if you took the oatmeal from the locker and delivered it to me."}
      - {level: 3, styles: [question, casual_verb], text: "can you grab the oatmeal off the locker and bring it to me?"}
  - grammar: thesis
    arena: harbour_flat
    original: "look for a person in the saloon and say the name of your team"
    tasks: [["find_person_in_room", ["saloon"]], ["wait_for_user_instruction", ["the_name_of_your_team"]]]
    rewordings:
      - {level: 1, styles: [polite, reorder], text: "Please search the saloon for a person and, once you have found them, say the name of your team."}
      - {level: 3, styles: [ellipsis, punctuation], text: "saloon -- find a person, say the name of your team."}
  - grammar: thesis
    arena: harbour_flat
    original: "go to the cabin and look for the towel"
    tasks: [["update_object_location", ["towel", "cabin"]], ["get_object", ["towel", "cabin"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would ask that you proceed to the cabin and look for the towel there."}
      - {level: 3, styles: [casual_verb], text: "Pop into the cabin and look for the towel."}
  - grammar: thesis
    arena: harbour_flat
    original: "look for the calling person in the vestibule and follow her"
    tasks: [["update_object_location", ["man_call", "vestibule"]], ["get_object", ["man_call"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please look for the person who is calling in the vestibule, and then follow her."}
      - {level: 3, styles: [reorder, ellipsis, pronoun], text: "The calling person in the vestibule, look for her and follow her."}
  - grammar: thesis
    arena: harbour_flat
    original: "grasp the towel from the navigation console and carry it to the navigation console"
    tasks: [["update_object_location", ["towel", "navigation_console"]], ["get_object", ["towel", "navigation_console"]], ["put_object_in_location", ["navigation_console", "towel"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Kindly grasp the towel that is on the navigation console and carry it back to the navigation console."}
      - {level: 3, styles: [casual_verb], text: "grab the towel off the navigation console and carry it to the navigation console"}
  - grammar: thesis
    arena: harbour_flat
    original: "get into the vestibule, find a person and follow her to the galley"
    tasks: [["update_object_location", ["man", "vestibule"]], ["get_object", ["man", "galley"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Upon entering the vestibule, please find a person and follow her to the galley."}
      - {level: 3, styles: [split, ellipsis], text: "Go into the vestibule. Find a person, follow her to the galley."}
  - grammar: thesis
    arena: harbour_flat
    original: "find a person in the cabin and follow her to the saloon"
    tasks: [["update_object_location", ["man", "cabin"]], ["get_object", ["man", "saloon"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to find a person in the cabin and follow her to the saloon?"}
      - {level: 3, styles: [filler, casual_verb], text: "okay so, find a person in the cabin and follow her over to the saloon"}
  - grammar: thesis
    arena: harbour_flat
    original: "find the calling person in the vestibule and say what time is it"
    tasks: [["find_person_in_room", ["man_call", "vestibule"]], ["wait_for_user_instruction", ["what_time_is_it"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please find the person who is calling in the vestibule and say what time is it."}
      - {level: 3, styles: [filler, punctuation, reorder], text: "um, the calling person in the vestibule? find them and say what time is it"}
  - grammar: thesis
    arena: harbour_flat
    original: "take the oatmeal from the pantry and bring it to Ingrid at the washroom"
    tasks: [["update_object_location", ["oatmeal", "pantry"]], ["get_object", ["oatmeal", "pantry"]], ["find_person_in_room", ["ingrid", "washroom"]], ["handover_object", ["oatmeal"]]]
    rewordings:
      - {level: 1, styles: [relative], text: "I need you to take the oatmeal from the pantry and bring it to Ingrid, who is at the washroom."}
      - {level: 3, styles: [casual_verb], text: "grab the oatmeal from the pantry and bring it over to Ingrid at the washroom"}
  - grammar: thesis
    arena: harbour_flat
    original: "get the towel from the slop pail and take it to me"
    tasks: [["update_object_location", ["towel", "slop_pail"]], ["get_object", ["towel", "slop_pail"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["towel", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please get the towel from the slop pail and take it to me?"}
      - {level: 3, styles: [ellipsis, casual_verb, punctuation], text: "Towel from the Slop Pail... bring it to me!"}
  - grammar: thesis
    arena: harbour_flat
    original: "go to the washroom, find a person and tell the date"
    tasks: [["find_person_in_room", ["washroom"]], ["wait_for_user_instruction", ["the_date"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please proceed to the washroom, where you are to find a person and tell the date."}
      - {level: 3, styles: [casual_verb, contraction], text: "hit the washroom, find a person and tell 'em the date"}
  - grammar: thesis
    arena: harbour_flat
    original: "navigate to the galley, look for a person and speak the name of your team"
    tasks: [["find_person_in_room", ["galley"]], ["wait_for_user_instruction", ["the_name_of_your_team"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Navigate to the galley and look for a person; once found, kindly speak the name of your team."}
      - {level: 3, styles: [casual_verb], text: "get over to the galley, look for a person, and tell them the name of your team"}
  - grammar: thesis
    arena: harbour_flat
    original: "look for the calling person in the galley and speak the time"
    tasks: [["find_person_in_room", ["man_call", "galley"]], ["wait_for_user_instruction", ["the_time"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please look for the person who is calling in the galley and tell them the time."}
      - {level: 3, styles: [reorder, ellipsis], text: "The calling person in the galley: look for them and say the time."}
  - grammar: thesis
    arena: harbour_flat
    original: "get the towel from the vanity and carry it to the counter"
    tasks: [["update_object_location", ["towel", "vanity"]], ["get_object", ["towel", "vanity"]], ["put_object_in_location", ["counter", "towel"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly retrieve the towel from the vanity and carry it to the counter."}
      - {level: 3, styles: [casual_verb], text: "Take the towel off the vanity and drop it off at the counter."}
  - grammar: thesis
    arena: harbour_flat
    original: "find the calling person in the saloon and speak your name"
    tasks: [["find_person_in_room", ["man_call", "saloon"]], ["wait_for_user_instruction", ["your_name"]]]
    rewordings:
      - {level: 1, styles: [polite, question, described, relative], text: "Would you please find the person who is calling in the saloon and speak your name to them?"}
      - {level: 3, styles: [ellipsis, punctuation], text: "calling person in the saloon -- find them, say your name."}
  - grammar: thesis
    arena: harbour_flat
    original: "look for a person in the washroom and answer a question"
    tasks: [["find_person_in_room", ["washroom"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please look for a person in the washroom, and when you find one, answer a question."}
      - {level: 3, styles: [casual_verb], text: "Search for a person in the washroom and answer a question."}
  - grammar: thesis
    arena: harbour_flat
    original: "get the oatmeal from the slop pail and take it to Marta in the washroom"
    tasks: [["update_object_location", ["oatmeal", "slop_pail"]], ["get_object", ["oatmeal", "slop_pail"]], ["find_person_in_room", ["marta", "washroom"]], ["handover_object", ["oatmeal"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, reorder, pronoun], text: "Marta, who is in the washroom, should receive the oatmeal; please get it from the slop pail and take it to her."}
      - {level: 3, styles: [casual_verb], text: "grab the oatmeal off the slop pail and hand it to Marta in the washroom"}
  - grammar: thesis
    arena: harbour_flat
    original: "navigate to the washroom, look for a person and say what day is today"
    tasks: [["find_person_in_room", ["washroom"]], ["wait_for_user_instruction", ["what_day_is_today"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you navigate to the washroom, look for a person there, and say what day is today to them?"}
      - {level: 3, styles: [ellipsis, split], text: "Washroom. Look for a person and say what day is today."}
  - grammar: thesis
    arena: harbour_flat
    original: "find a person in the saloon and say what day is tomorrow"
    tasks: [["find_person_in_room", ["saloon"]], ["wait_for_user_instruction", ["what_day_is_tomorrow"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to find a person in the saloon and then say what day is tomorrow."}
      - {level: 3, styles: [filler], text: "Um, find a person in the saloon and just say what day is tomorrow."}
  - grammar: thesis
    arena: harbour_flat
    original: "look for the calling person in the galley and follow her to the cabin"
    tasks: [["update_object_location", ["man_call", "galley"]], ["get_object", ["man_call", "cabin"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please look for the person who is calling in the galley and follow her to the cabin."}
      - {level: 3, styles: [casual_verb], text: "Go find the calling person in the galley and follow her over to the cabin."}
  - grammar: thesis
    arena: harbour_flat
    original: "take the towel from the slop pail and take it to Ingrid which is in the cabin"
    tasks: [["update_object_location", ["towel", "slop_pail"]], ["get_object", ["towel", "slop_pail"]], ["find_person_in_room", ["ingrid", "cabin"]], ["handover_object", ["towel"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please take the towel from the slop pail and take it to Ingrid, who is in the cabin."}
      - {level: 3, styles: [contraction, split, reorder, pronoun, casual_verb], text: "Ingrid's in the cabin. Grab the towel from the slop pail and take it to her."}
  - grammar: thesis
    arena: harbour_flat
    original: "grasp the towel from the vanity and bring it to Oskar which is in the washroom"
    tasks: [["update_object_location", ["towel", "vanity"]], ["get_object", ["towel", "vanity"]], ["find_person_in_room", ["oskar", "washroom"]], ["handover_object", ["towel"]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Would you grasp the towel from the vanity and bring it to Oskar, who is in the washroom?"}
      - {level: 3, styles: [casual_verb], text: "grab the towel off the vanity n bring it to Oskar in the washroom"}
  - grammar: thesis
    arena: harbour_flat
    original: "find the calling person in the saloon and answer a question"
    tasks: [["find_person_in_room", ["man_call", "saloon"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative, punctuation], text: "Please find the person who is calling in the saloon; afterwards, answer a question."}
      - {level: 3, styles: [casual_verb, punctuation], text: "Go find the calling person in the saloon and answer a question, yeah?"}
  - grammar: thesis
    arena: harbour_flat
    original: "get the oatmeal from the navigation console and carry it to the pantry"
    tasks: [["update_object_location", ["oatmeal", "navigation_console"]], ["get_object", ["oatmeal", "navigation_console"]], ["put_object_in_location", ["pantry", "oatmeal"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please get the oatmeal from the navigation console and subsequently carry it to the pantry."}
      - {level: 3, styles: [question, casual_verb], text: "Can you move the oatmeal from the navigation console over to the pantry?"}
  - grammar: thesis
    arena: harbour_flat
    original: "find the calling person in the washroom and say the day of the month"
    tasks: [["find_person_in_room", ["man_call", "washroom"]], ["wait_for_user_instruction", ["the_day_of_the_month"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Kindly find the person who is calling in the washroom and say the day of the month."}
      - {level: 3, styles: [contraction, ellipsis], text: "Find the calling person in the washroom, tell 'em the day of the month."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "pick up the cider from the vanity, put it on the slop pail, and navigate to the navigation console."
    tasks: [["update_object_location", ["cider", "vanity"]], ["get_object", ["cider", "vanity"]], ["put_object_in_location", ["slop_pail", "cider"]], ["go_to_location", ["navigation_console"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please pick up the cider from the vanity and put it on the slop pail; afterwards, navigate to the navigation console."}
      - {level: 3, styles: [casual_verb], text: "grab the cider off the vanity, drop it on the slop pail, then head to the navigation console"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "take the comb from the pantry, deliver it on the counter, and say something about yourself."
    tasks: [["update_object_location", ["comb", "pantry"]], ["get_object", ["comb", "pantry"]], ["put_object_in_location", ["counter", "comb"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to take the comb from the pantry and deliver it on the counter, after which you should say something about yourself."}
      - {level: 3, styles: [split, casual_verb], text: "Move the comb from the pantry to the counter. Then say something about yourself."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the locker, take the pillowcase, and deliver it on the slop pail."
    tasks: [["update_object_location", ["pillowcase", "locker"]], ["get_object", ["pillowcase", "locker"]], ["put_object_in_location", ["slop_pail", "pillowcase"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the locker, take the pillowcase that is there, and deliver it on the slop pail."}
      - {level: 3, styles: [ellipsis, punctuation, casual_verb], text: "pillowcase at the locker -- grab it and put it on the slop pail"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "say the time, tell a joke, and navigate to the locker."
    tasks: [["wait_for_user_instruction", ["the_time"]], ["wait_for_user_instruction", ["a_joke"]], ["go_to_location", ["locker"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "First, please say the time; then tell a joke; finally, navigate to the locker."}
      - {level: 3, styles: [casual_verb, punctuation], text: "say the time, tell a joke... then head to the Locker"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the counter, take the crackers, and give it to Oskar in the sofa."
    tasks: [["update_object_location", ["crackers", "counter"]], ["get_object", ["crackers", "counter"]], ["find_person_in_room", ["oskar", "sofa"]], ["handover_object", ["crackers"]]]
    rewordings:
      - {level: 1, styles: [polite, question, relative], text: "Could you navigate to the counter, take the crackers, and give them to Oskar, who is in the sofa?"}
      - {level: 3, styles: [casual_verb, contraction], text: "Grab the crackers from the counter and give 'em to Oskar in the sofa."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "locate Ingrid in the bunk, answer a question, and say your team's name."
    tasks: [["find_person_in_room", ["ingrid", "bunk"]], ["wait_for_user_instruction", ["a_question"]], ["wait_for_user_instruction", ["your_teams_name"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun, punctuation], text: "Please locate Ingrid in the bunk; once you have found her, answer a question and say your team's name."}
      - {level: 3, styles: [pronoun, casual_verb], text: "Find Ingrid in the bunk, answer a question and tell her your team's name."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the navigation console, tell something about yourself, and navigate to the vanity."
    tasks: [["go_to_location", ["navigation_console"]], ["wait_for_user_instruction", ["something_about_yourself"]], ["go_to_location", ["vanity"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly go to the navigation console, tell something about yourself there, and then navigate to the vanity?"}
      - {level: 3, styles: [casual_verb], text: "Head to the navigation console, tell something about yourself, then go to the vanity."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "get the pillowcase from the slop pail, navigate to the sofa, and give it to Marta."
    tasks: [["update_object_location", ["pillowcase", "slop_pail"]], ["get_object", ["pillowcase", "slop_pail"]], ["find_person_in_room", ["marta", "sofa"]], ["handover_object", ["pillowcase"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please get the pillowcase from the slop pail, navigate to the sofa, and give it to Marta there."}
      - {level: 3, styles: [casual_verb], text: "grab the pillowcase off the slop pail, then head to the sofa and hand it to Marta"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "find Oskar in the sofa, get the pillowcase from the locker, deliver it to me, and answer a question."
    tasks: [["find_person_in_room", ["oskar", "sofa"]], ["update_object_location", ["pillowcase", "locker"]], ["get_object", ["pillowcase", "locker"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["pillowcase", "current_loc"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [split], text: "First find Oskar in the sofa. After that, get the pillowcase from the locker and deliver it to me, and finally answer a question."}
      - {level: 3, styles: [casual_verb], text: "Find Oskar in the sofa, then bring me the pillowcase from the locker and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "look for Ingrid in the navigation console, grasp the crackers from the locker, and bring it to Oskar in the bunk."
    tasks: [["find_person_in_room", ["ingrid", "navigation_console"]], ["update_object_location", ["crackers", "locker"]], ["get_object", ["crackers", "locker"]], ["find_person_in_room", ["oskar", "bunk"]], ["handover_object", ["crackers"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, punctuation], text: "Kindly look for Ingrid in the navigation console; subsequently, grasp the crackers from the locker and bring them to Oskar, who is in the bunk."}
      - {level: 3, styles: [casual_verb, contraction], text: "Look for Ingrid in the navigation console, then grab the crackers off the locker and take 'em to Oskar in the bunk."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell a joke, pick up the cider from the counter, deliver it to Marta in the bunk, and answer a question."
    tasks: [["wait_for_user_instruction", ["a_joke"]], ["update_object_location", ["cider", "counter"]], ["get_object", ["cider", "counter"]], ["find_person_in_room", ["marta", "bunk"]], ["handover_object", ["cider"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, split], text: "Please begin by telling a joke. Then pick up the cider from the counter, deliver it to Marta in the bunk, and answer a question."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "tell a joke, grab the cider off the counter, hand it to Marta in the bunk, answer a question"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell the day of the month, find Ingrid in the sofa, and locate Oskar in the sofa."
    tasks: [["wait_for_user_instruction", ["the_day_of_the_month"]], ["find_person_in_room", ["ingrid", "sofa"]], ["find_person_in_room", ["oskar", "sofa"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you tell the day of the month, then find Ingrid in the sofa, and afterwards locate Oskar in the sofa as well?"}
      - {level: 3, styles: [split, ellipsis], text: "Tell the day of the month. Then find Ingrid in the sofa, and Oskar in the sofa too."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "take the comb from the counter, take the pillowcase from the pantry, and bring it to Oskar in the bunk."
    tasks: [["update_object_location", ["comb", "counter"]], ["get_object", ["comb", "counter"]], ["update_object_location", ["pillowcase", "pantry"]], ["get_object", ["pillowcase", "pantry"]], ["find_person_in_room", ["oskar", "bunk"]], ["handover_object", ["pillowcase"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please take the comb from the counter, then take the pillowcase from the pantry and bring the pillowcase to Oskar in the bunk."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Grab the comb from the counter, then the pillowcase from the pantry, and take it to Oskar in the bunk."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "get the crackers from the slop pail, go to the navigation console, and pick up the compass from the locker."
    tasks: [["update_object_location", ["crackers", "slop_pail"]], ["get_object", ["crackers", "slop_pail"]], ["go_to_location", ["navigation_console"]], ["update_object_location", ["compass", "locker"]], ["get_object", ["compass", "locker"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you please get the crackers from the slop pail, proceed to the navigation console, and then pick up the compass from the locker?"}
      - {level: 3, styles: [casual_verb], text: "Grab the crackers off the slop pail, swing by the navigation console, then pick up the compass from the locker."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the sofa, look for Ingrid, and answer a question."
    tasks: [["find_person_in_room", ["ingrid", "sofa"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please go to the sofa, where you should look for Ingrid and answer a question."}
      - {level: 3, styles: [contraction, reorder, pronoun], text: "Ingrid's at the sofa, go find her and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "take the compass from the pantry, hand it to me, and find Ingrid in the navigation console."
    tasks: [["update_object_location", ["compass", "pantry"]], ["get_object", ["compass", "pantry"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["compass", "current_loc"]], ["find_person_in_room", ["ingrid", "navigation_console"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "I would like you to take the compass from the pantry and hand it to me; after that, find Ingrid in the navigation console."}
      - {level: 3, styles: [casual_verb], text: "Bring me the compass from the pantry, then find Ingrid in the navigation console."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "say the day of the month, get the toothpaste from the slop pail, and place it on the navigation console."
    tasks: [["wait_for_user_instruction", ["the_day_of_the_month"]], ["update_object_location", ["toothpaste", "slop_pail"]], ["get_object", ["toothpaste", "slop_pail"]], ["put_object_in_location", ["navigation_console", "toothpaste"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please say the day of the month, and afterwards get the toothpaste from the slop pail and place it on the navigation console."}
      - {level: 3, styles: [filler, casual_verb], text: "um, say the day of the month, then move the toothpaste from the slop pail onto the navigation console"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the counter, take the cider from the vanity, give it to me, and answer a question."
    tasks: [["go_to_location", ["counter"]], ["update_object_location", ["cider", "vanity"]], ["get_object", ["cider", "vanity"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["cider", "current_loc"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you navigate to the counter, then take the cider from the vanity, give it to me, and answer a question?"}
      - {level: 3, styles: [split, casual_verb], text: "Go to the counter. Grab the cider from the vanity, give it to me, and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the pantry, take the comb from the counter, and deliver it to me."
    tasks: [["go_to_location", ["pantry"]], ["update_object_location", ["comb", "counter"]], ["get_object", ["comb", "counter"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["comb", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Please go to the pantry first; then take the comb from the counter and deliver it to me."}
      - {level: 3, styles: [casual_verb], text: "go to the pantry, then bring me the comb from the counter"}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell what day is today, get the cider from the pantry, bring it to me, and answer a question."
    tasks: [["wait_for_user_instruction", ["what_day_is_today"]], ["update_object_location", ["cider", "pantry"]], ["get_object", ["cider", "pantry"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["cider", "current_loc"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please tell what day is today, then get the cider from the pantry, bring it to me, and finally answer a question."}
      - {level: 3, styles: [filler, casual_verb, punctuation], text: "Okay so -- tell what day is today, grab me the cider from the pantry, and answer a question."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell your team's affiliation, go to the navigation console, and say something about yourself."
    tasks: [["wait_for_user_instruction", ["your_teams_affiliation"]], ["go_to_location", ["navigation_console"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would ask you to tell your team's affiliation, go to the navigation console, and then say something about yourself."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "Tell your team's affiliation, head to the navigation console, say something about yourself."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "tell what day is tomorrow, find Oskar in the navigation console, and look for Marta in the bunk."
    tasks: [["wait_for_user_instruction", ["what_day_is_tomorrow"]], ["find_person_in_room", ["oskar", "navigation_console"]], ["find_person_in_room", ["marta", "bunk"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell what day is tomorrow, then find Oskar in the navigation console and, after that, look for Marta in the bunk?"}
      - {level: 3, styles: [split], text: "Tell what day is tomorrow. Then find Oskar in the navigation console and look for Marta in the bunk."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "navigate to the locker, say your team's country, and find Oskar in the sofa."
    tasks: [["go_to_location", ["locker"]], ["wait_for_user_instruction", ["your_teams_country"]], ["find_person_in_room", ["oskar", "sofa"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the locker, where you should say your team's country, and then find Oskar in the sofa."}
      - {level: 3, styles: [casual_verb], text: "Head to the locker, say your team's country, then find Oskar in the sofa."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "grasp the toothpaste from the locker, place it on the vanity, and take the pillowcase from the locker."
    tasks: [["update_object_location", ["toothpaste", "locker"]], ["get_object", ["toothpaste", "locker"]], ["put_object_in_location", ["vanity", "toothpaste"]], ["update_object_location", ["pillowcase", "locker"]], ["get_object", ["pillowcase", "locker"]]]
    rewordings:
      - {level: 1, styles: [polite, punctuation], text: "Kindly grasp the toothpaste from the locker and place it on the vanity; afterwards, take the pillowcase from the locker."}
      - {level: 3, styles: [casual_verb], text: "Move the toothpaste from the locker to the vanity, then grab the pillowcase from the locker."}
  - grammar: 2016-cat1
    arena: harbour_flat
    original: "go to the vanity, grasp the toothpaste, and deliver it to me."
    tasks: [["update_object_location", ["toothpaste", "vanity"]], ["get_object", ["toothpaste", "vanity"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["toothpaste", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you go to the vanity, grasp the toothpaste there, and deliver it to me?"}
      - {level: 3, styles: [question, casual_verb, ellipsis], text: "Can you grab me the toothpaste from the vanity?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "answer the question of the person pointing to the right in the cabin"
    structure: answerToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "cabin", "pointing_right"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please locate the person who is pointing to the right in the cabin and answer the question of that person."}
      - {level: 2, styles: [reorder, contraction, punctuation], text: "In the cabin, there's a person pointing to the right -- answer their question."}
      - {level: 3, styles: [ellipsis, punctuation], text: "cabin, person pointing to the right: answer the question"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "bring me a compass from the counter"
    structure: bringMeObjFromPlcmt
    tasks: [["update_object_location", ["compass", "counter"]], ["get_object", ["compass", "counter"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["compass", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you be so kind as to bring me a compass from the counter?"}
      - {level: 2, styles: [reorder, question, punctuation], text: "There should be a compass on the counter; could you bring it to me?"}
      - {level: 3, styles: [casual_verb, punctuation], text: "grab me a compass off the COUNTER pls"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me how many people in the vestibule are wearing black sweaters"
    structure: countClothPrsInRoom
    tasks: [["count_people", ["vestibule", "black", "sweater"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would like you to tell me the number of people in the vestibule who are wearing black sweaters."}
      - {level: 2, styles: [reorder, question, split], text: "In the vestibule, how many people are wearing black sweaters? Tell me."}
      - {level: 3, styles: [question, ellipsis], text: "how many people in the vestibule are wearing black sweaters?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me how many provisions there are on the locker"
    structure: countObjOnPlcmt
    tasks: [["count_objects", ["provisions", "locker"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please count the provisions on the locker and tell me how many there are?"}
      - {level: 2, styles: [question, split], text: "How many provisions are there on the locker? Let me know."}
      - {level: 3, styles: [filler, question, ellipsis], text: "uh, how many provisions on the locker?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me how many waving persons are in the saloon"
    structure: countPrsInRoom
    tasks: [["count_people", ["saloon", "waving"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please inform me how many persons who are waving are present in the saloon."}
      - {level: 2, styles: [reorder, question, split], text: "In the saloon, how many waving persons are there? Tell me."}
      - {level: 3, styles: [question, ellipsis], text: "how many waving persons in the saloon?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "follow oskar from the navigation console to the washroom"
    structure: followNameFromBeacToRoom
    tasks: [["find_person_in_room", ["oskar", "navigation_console"]], ["follow_person", ["oskar", "washroom"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to the navigation console, find Oskar, and follow him from there to the washroom."}
      - {level: 2, styles: [reorder, pronoun, punctuation], text: "Oskar is at the navigation console; follow him from there to the washroom."}
      - {level: 3, styles: [ellipsis, pronoun, punctuation, reorder], text: "Oskar, navigation console to washroom -- follow him."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "follow the person raising their right arm at the navigation console"
    structure: followPrsAtLoc
    tasks: [["find_person_in_room", ["man", "navigation_console", "raising_right_arm"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Kindly follow the person who is raising their right arm at the navigation console."}
      - {level: 2, styles: [split, reorder, contraction], text: "At the navigation console there's a person raising their right arm. Follow them."}
      - {level: 3, styles: [question, punctuation], text: "see the person raising their right arm at the navigation console? follow them"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "guide the person wearing a black shirt from the slop pail to the locker"
    structure: guideClothPrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "slop_pail", "black", "shirt"]], ["guide_person", ["man", "locker"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please escort the person who is wearing a black shirt from the slop pail to the locker."}
      - {level: 2, styles: [reorder, contraction, punctuation], text: "There's a person wearing a black shirt at the slop pail; guide them to the locker."}
      - {level: 3, styles: [casual_verb, described], text: "take the person in the black shirt from the slop pail to the locker"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "escort marta from the slop pail to the cabin"
    structure: guideNameFromBeacToBeac
    tasks: [["find_person_in_room", ["marta", "slop_pail"]], ["guide_person", ["marta", "cabin"]]]
    rewordings:
      - {level: 1, styles: [reorder, pronoun, polite, punctuation], text: "Marta is at the slop pail; please escort her from there to the cabin."}
      - {level: 2, styles: [question], text: "Could you escort Marta from the slop pail over to the cabin?"}
      - {level: 3, styles: [casual_verb], text: "walk Marta from the slop pail to the cabin"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "escort the person pointing to the left from the sofa to the slop pail"
    structure: guidePrsFromBeacToBeac
    tasks: [["find_person_in_room", ["man", "sofa", "pointing_left"]], ["guide_person", ["man", "slop_pail"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "I would like you to escort the person who is pointing to the left from the sofa to the slop pail."}
      - {level: 2, styles: [split, reorder], text: "At the sofa there is a person pointing to the left. Escort them to the slop pail."}
      - {level: 3, styles: [casual_verb], text: "walk the person pointing to the left from the sofa over to the slop pail"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet oskar at the pantry then look for them in the galley"
    structure: meetNameAtLocThenFindInRm
    tasks: [["meet_person", ["oskar", "pantry"]], ["find_person_in_room", ["oskar", "galley"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please meet Oskar at the pantry, and afterwards look for him in the galley."}
      - {level: 2, styles: [split, pronoun], text: "First meet Oskar at the pantry. Then look for him in the galley."}
      - {level: 3, styles: [pronoun, casual_verb], text: "meet oskar at the pantry, then find him in the galley"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "say your teams affiliation to the person raising their left arm in the cabin"
    structure: talkInfoToGestPrsInRoom
    tasks: [["find_person_in_room", ["man", "cabin", "raising_left_arm"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative, reorder], text: "Please go to the cabin, find the person who is raising their left arm, and say your teams affiliation to them."}
      - {level: 2, styles: [contraction, reorder, punctuation], text: "There's a person raising their left arm in the cabin; tell them your teams affiliation."}
      - {level: 3, styles: [casual_verb], text: "tell the person raising their left arm in the cabin your teams affiliation"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me what is the heaviest provision on the locker"
    structure: tellCatPropOnPlcmt
    tasks: [["tell_extreme_object", ["heaviest", "locker", "provisions"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please tell me what the heaviest provision on the locker is?"}
      - {level: 2, styles: [contraction, reorder], text: "Look at the locker and tell me what's the heaviest provision there."}
      - {level: 3, styles: [ellipsis, question], text: "heaviest provision on the locker?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me what is the largest object on the counter"
    structure: tellObjPropOnPlcmt
    tasks: [["tell_extreme_object", ["largest", "counter"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to tell me what the largest object on the counter is."}
      - {level: 2, styles: [reorder, contraction, question, polite], text: "On the counter, what's the largest object? Tell me, please."}
      - {level: 3, styles: [contraction, question], text: "what's the largest object on the counter?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell the pose of the person at the slop pail to the person at the sofa"
    structure: tellPrsInfoAtLocToPrsAtLoc
    tasks: [["tell_person_info", ["pose", "slop_pail", "sofa"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please find out the pose of the person at the slop pail and then tell it to the person at the sofa."}
      - {level: 2, styles: [casual_verb], text: "Check the pose of the person at the slop pail, then go tell it to the person at the sofa."}
      - {level: 3, styles: [reorder], text: "tell the person at the sofa the pose of the person at the slop pail"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "tell me the pose of the person at the navigation console"
    structure: tellPrsInfoInLoc
    tasks: [["tell_person_info", ["pose", "navigation_console"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you tell me what the pose of the person at the navigation console is?"}
      - {level: 2, styles: [split, contraction, question], text: "There's a person at the navigation console. What's their pose? Tell me."}
      - {level: 3, styles: [contraction, question], text: "what's the pose of the person at the navigation console?"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the pantry then locate a cider and grasp it and bring it to marta in the cabin"
    structure: goToLoc+findObj+takeObj+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["cider", "pantry"]], ["get_object", ["cider", "pantry"]], ["find_person_in_room", ["marta", "cabin"]], ["handover_object", ["cider"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "Please navigate to the pantry, where you should locate a cider, grasp it, and then bring it to Marta, who is in the cabin."}
      - {level: 2, styles: [split, casual_verb], text: "Go to the pantry and find a cider. Pick it up and bring it to Marta in the cabin."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "grab a cider from the pantry n take it to marta in the cabin"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the pantry then find a comb and grasp it and give it to the waving person in the cabin"
    structure: goToLoc+findObj+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["comb", "pantry"]], ["get_object", ["comb", "pantry"]], ["find_person_in_room", ["man", "cabin", "waving"]], ["handover_object", ["comb"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please proceed to the pantry, find a comb, grasp it, and give it to the person who is waving in the cabin."}
      - {level: 2, styles: [casual_verb, contraction, punctuation], text: "Head to the pantry and find a comb; once you've grabbed it, give it to the waving person in the cabin."}
      - {level: 3, styles: [casual_verb], text: "get a comb from the pantry and hand it to the waving person in the cabin"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the pantry then look for a lemonade and fetch it and put it on the locker"
    structure: goToLoc+findObj+takeObj+placeObjOnPlcmt
    tasks: [["update_object_location", ["lemonade", "pantry"]], ["get_object", ["lemonade", "pantry"]], ["put_object_in_location", ["locker", "lemonade"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Kindly navigate to the pantry, look for a lemonade there, fetch it, and put it on the locker."}
      - {level: 2, styles: [question, contraction, reorder], text: "Could you go to the pantry, look for a lemonade and put it on the locker once you've fetched it?"}
      - {level: 3, styles: [ellipsis, polite], text: "lemonade from the pantry onto the locker, please"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the vanity then find the person raising their right arm and answer a question"
    structure: goToLoc+findPrs+answerQuestion
    tasks: [["find_person_in_room", ["man", "vanity", "raising_right_arm"]], ["wait_for_user_instruction", ["a_question"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please go to the vanity and, once there, find the person who is raising their right arm and answer a question."}
      - {level: 2, styles: [split, casual_verb], text: "Head over to the vanity. Find the person raising their right arm there, and answer a question."}
      - {level: 3, styles: [reorder], text: "At the vanity, find the person raising their right arm and answer a question."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the sofa then look for the person raising their left arm and follow them to the vanity"
    structure: goToLoc+findPrs+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "sofa", "raising_left_arm"]], ["follow_person", ["man", "vanity"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please navigate to the sofa, look for the person who is raising their left arm, and follow that person to the vanity."}
      - {level: 2, styles: [split, casual_verb, punctuation], text: "Go over to the sofa; there should be a person raising their left arm. Follow them to the vanity."}
      - {level: 3, styles: [casual_verb, ellipsis], text: "head to the sofa, find the person raising their left arm, follow them to the vanity"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the navigation console then locate the person raising their right arm and say your teams country"
    structure: goToLoc+findPrs+talkInfo
    tasks: [["find_person_in_room", ["man", "navigation_console", "raising_right_arm"]], ["wait_for_user_instruction", ["your_teams_country"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please navigate to the navigation console, locate the person who is raising their right arm, and say your teams country to them."}
      - {level: 2, styles: [contraction, reorder], text: "Once you're at the navigation console, locate the person raising their right arm and say your teams country."}
      - {level: 3, styles: [filler, casual_verb], text: "Okay so, go to the navigation console, find the person raising their right arm and tell them your teams country."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "go to the cabin then look for the lying person and lead them to the vanity"
    structure: goToLoc+findPrs+guidePrsToBeacon
    tasks: [["find_person_in_room", ["man", "cabin", "lying"]], ["guide_person", ["man", "vanity"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please go to the cabin, look for the person who is lying, and lead them to the vanity."}
      - {level: 2, styles: [reorder, contraction, punctuation], text: "In the cabin there's a lying person; find them and lead them to the vanity."}
      - {level: 3, styles: [casual_verb], text: "go to the cabin, find the lying person and take them to the vanity"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "navigate to the pantry then meet oskar and guide them to the vanity"
    structure: goToLoc+meetName+guidePrsToBeacon
    tasks: [["meet_person", ["oskar", "pantry"]], ["guide_person", ["oskar", "vanity"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please navigate to the pantry, where you will meet Oskar, and then guide him to the vanity."}
      - {level: 2, styles: [split, pronoun], text: "Go to the pantry and meet Oskar. After that, guide him to the vanity."}
      - {level: 3, styles: [casual_verb, pronoun, ellipsis], text: "head to the pantry, meet oskar, take him to the vanity"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "locate a grooming item in the saloon then get it and bring it to me"
    structure: findObjInRoom+takeObj+deliverObjToMe
    tasks: [["update_object_location", ["grooming", "saloon"]], ["get_object", ["grooming", "saloon"]], ["save_position", ["current_loc"]], ["deliver_in_position", ["grooming", "current_loc"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Could you please locate a grooming item in the saloon, get it, and bring it to me?"}
      - {level: 2, styles: [split, reorder], text: "There should be a grooming item in the saloon. Find it and bring it to me."}
      - {level: 3, styles: [casual_verb], text: "grab me a grooming item from the saloon"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "find an instrument in the vestibule then fetch it and deliver it to the waving person in the galley"
    structure: findObjInRoom+takeObj+deliverObjToPrsInRoom
    tasks: [["update_object_location", ["instruments", "vestibule"]], ["get_object", ["instruments", "vestibule"]], ["find_person_in_room", ["man", "galley", "waving"]], ["handover_object", ["instruments"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please find an instrument in the vestibule, fetch it, and deliver it to the person who is waving in the galley."}
      - {level: 2, styles: [question, casual_verb], text: "Find an instrument in the vestibule and take it to the waving person in the galley, would you?"}
      - {level: 3, styles: [ellipsis, polite], text: "instrument from the vestibule to the waving person in the galley, thanks"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "find a towel in the galley then grasp it and put it on the pantry"
    structure: findObjInRoom+takeObj+placeObjOnPlcmt
    tasks: [["update_object_location", ["towel", "galley"]], ["get_object", ["towel", "galley"]], ["put_object_in_location", ["pantry", "towel"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "I would like you to find a towel in the galley, grasp it, and subsequently put it on the pantry."}
      - {level: 2, styles: [question, casual_verb], text: "Could you find a towel in the galley, pick it up and put it on the pantry?"}
      - {level: 3, styles: [casual_verb], text: "move a towel from the galley to the pantry"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "introduce yourself to marta in the cabin and tell your teams affiliation"
    structure: greetNameInRm+talkInfo
    tasks: [["find_person_in_room", ["marta", "cabin"]], ["greet_person", ["marta"]], ["wait_for_user_instruction", ["your_teams_affiliation"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to the cabin, introduce yourself to Marta, and tell her your teams affiliation."}
      - {level: 2, styles: [split, contraction, pronoun, reorder], text: "Marta's in the cabin. Introduce yourself to her and tell her your teams affiliation."}
      - {level: 3, styles: [filler, pronoun], text: "um, introduce yourself to marta in the cabin and tell her your teams affiliation"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "introduce yourself to oskar in the washroom and follow them to the sofa"
    structure: greetNameInRm+followPrsToRoom
    tasks: [["find_person_in_room", ["oskar", "washroom"]], ["greet_person", ["oskar"]], ["follow_person", ["oskar", "sofa"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Kindly introduce yourself to Oskar, who is in the washroom, and then follow him to the sofa."}
      - {level: 2, styles: [reorder, pronoun], text: "In the washroom, introduce yourself to Oskar, then follow him to the sofa."}
      - {level: 3, styles: [pronoun, punctuation], text: "introduce yourself to oskar in the washroom n follow him to the sofa"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "say hello to marta in the cabin and take them to the navigation console"
    structure: greetNameInRm+guidePrsToBeacon
    tasks: [["find_person_in_room", ["marta", "cabin"]], ["greet_person", ["marta"]], ["guide_person", ["marta", "navigation_console"]]]
    rewordings:
      - {level: 1, styles: [polite, relative, pronoun], text: "Please say hello to Marta, who is in the cabin, and then take her to the navigation console."}
      - {level: 2, styles: [question, pronoun], text: "Could you say hello to Marta in the cabin and take her to the navigation console?"}
      - {level: 3, styles: [casual_verb, pronoun], text: "say hello to marta in the cabin, then walk her to the navigation console"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "fetch a pillowcase from the locker and deliver it to marta in the saloon"
    structure: takeObjFromPlcmt+deliverObjToNameAtBeac
    tasks: [["update_object_location", ["pillowcase", "locker"]], ["get_object", ["pillowcase", "locker"]], ["find_person_in_room", ["marta", "saloon"]], ["handover_object", ["pillowcase"]]]
    rewordings:
      - {level: 1, styles: [polite, relative], text: "I would appreciate it if you could fetch a pillowcase from the locker and deliver it to Marta, who is in the saloon."}
      - {level: 2, styles: [split, pronoun, punctuation], text: "Fetch a pillowcase from the locker. Marta is in the saloon; deliver it to her."}
      - {level: 3, styles: [casual_verb], text: "grab a pillowcase off the locker and give it to marta in the saloon"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "fetch a compass from the locker and place it on the slop pail"
    structure: takeObjFromPlcmt+placeObjOnPlcmt
    tasks: [["update_object_location", ["compass", "locker"]], ["get_object", ["compass", "locker"]], ["put_object_in_location", ["slop_pail", "compass"]]]
    rewordings:
      - {level: 1, styles: [polite, question], text: "Would you kindly fetch a compass from the locker and then place it on the slop pail?"}
      - {level: 2, styles: [casual_verb], text: "Take a compass off the locker and set it on the slop pail."}
      - {level: 3, styles: [ellipsis, punctuation], text: "compass from the locker -> onto the slop pail"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "grasp a beverage from the pantry and throw it in the trash"
    structure: takeObjFromPlcmt+putObjInTrash
    tasks: [["update_object_location", ["beverages", "pantry"]], ["get_object", ["beverages", "pantry"]], ["put_object_in_location", ["slop_pail", "beverages"]]]
    rewordings:
      - {level: 1, styles: [polite], text: "Please grasp a beverage from the pantry and dispose of it by throwing it in the trash."}
      - {level: 2, styles: [question], text: "Could you take a beverage from the pantry and throw it in the trash?"}
      - {level: 3, styles: [casual_verb], text: "grab a beverage from the pantry and toss it in the trash"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "locate a lying person in the washroom and answer a quiz"
    structure: findPrsInRoom+answerQuestion
    tasks: [["find_person_in_room", ["man", "washroom", "lying"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please locate a person who is lying in the washroom and answer a quiz."}
      - {level: 2, styles: [split, contraction], text: "There's a lying person in the washroom. Find them and answer a quiz."}
      - {level: 3, styles: [ellipsis], text: "find a lying person in the washroom, answer a quiz"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "locate a waving person in the vestibule and follow them"
    structure: findPrsInRoom+followPrs
    tasks: [["find_person_in_room", ["man", "vestibule", "waving"]], ["follow_person", ["man"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Kindly locate a person who is waving in the vestibule and follow them."}
      - {level: 2, styles: [reorder], text: "In the vestibule, find a waving person and follow them."}
      - {level: 3, styles: [contraction, casual_verb], text: "find a waving person in the vestibule and follow 'em"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "find a person raising their right arm in the vestibule and tell something about yourself"
    structure: findPrsInRoom+talkInfo
    tasks: [["find_person_in_room", ["man", "vestibule", "raising_right_arm"]], ["wait_for_user_instruction", ["something_about_yourself"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please find a person who is raising their right arm in the vestibule and tell something about yourself to them."}
      - {level: 2, styles: [filler, punctuation], text: "Find a person raising their right arm in the vestibule, then tell something about yourself, okay?"}
      - {level: 3, styles: [reorder], text: "go to the vestibule, find a person raising their right arm and tell something about yourself"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet ingrid in the galley and follow them"
    structure: meetPrsAtBeac+followPrs
    tasks: [["meet_person", ["ingrid", "galley"]], ["follow_person", ["ingrid"]]]
    rewordings:
      - {level: 1, styles: [polite, pronoun], text: "Please go to the galley and meet Ingrid, and once you have met her, follow her."}
      - {level: 2, styles: [pronoun], text: "Meet Ingrid in the galley, then follow her."}
      - {level: 3, styles: [contraction, pronoun, reorder, punctuation], text: "Ingrid's in the galley -- meet her and follow her."}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "meet oskar in the cabin and lead them to the navigation console"
    structure: meetPrsAtBeac+guidePrsToBeacon
    tasks: [["meet_person", ["oskar", "cabin"]], ["guide_person", ["oskar", "navigation_console"]]]
    rewordings:
      - {level: 1, styles: [polite, question, pronoun], text: "Would you please meet Oskar in the cabin and lead him to the navigation console?"}
      - {level: 2, styles: [split, pronoun, casual_verb], text: "Go meet Oskar in the cabin. Then lead him to the navigation console."}
      - {level: 3, styles: [casual_verb, pronoun], text: "meet oskar in the cabin n take him to the navigation console"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "introduce yourself to the person wearing a red coat in the cabin and answer a quiz"
    structure: greetClothDscInRm+answerQuestion
    tasks: [["find_person_in_room", ["man", "cabin", "red", "coat"]], ["greet_person", ["man"]], ["wait_for_user_instruction", ["quiz"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please introduce yourself to the person who is wearing a red coat in the cabin, and then answer a quiz."}
      - {level: 2, styles: [reorder], text: "In the cabin, introduce yourself to the person wearing a red coat and answer a quiz."}
      - {level: 3, styles: [described], text: "introduce yourself to the person in the red coat in the cabin, then answer a quiz"}
  - grammar: gpsr2024
    arena: harbour_flat
    original: "say hello to the person wearing a blue sweater in the vestibule and follow them to the bunk"
    structure: greetClothDscInRm+followPrsToRoom
    tasks: [["find_person_in_room", ["man", "vestibule", "blue", "sweater"]], ["greet_person", ["man"]], ["follow_person", ["man", "bunk"]]]
    rewordings:
      - {level: 1, styles: [polite, described, relative], text: "Please say hello to the person who is wearing a blue sweater in the vestibule, and then follow them to the bunk."}
      - {level: 2, styles: [split, contraction], text: "There's a person wearing a blue sweater in the vestibule. Say hello and follow them to the bunk."}
      - {level: 3, styles: [filler, described], text: "um, say hello to the person in the blue sweater in the vestibule and follow them to the bunk"}
