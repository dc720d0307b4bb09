# Ground truth of the 2024-2026 command set (command_set.yaml): the task list each main
# structure and follow-up means, from its fillers — never from the interpreter's templates
# (templates.yaml), which read the words; the tests compare the two.
#
# parts: structure or follow-up name ->
#   tasks:  [action_type, [params]]; a param is
#             $slot   the slot's canonical values (an object, a room; a gesture or a posture;
#                     a colour and a garment: two params), in the order said
#             @key    a value an earlier part set (see `sets`); @trash is the arena's trash bin
#             other   literal (man: a person, anyone; current_loc)
#   sets:   values later parts refer to as @key
#   prepares: true for a part that only takes the robot somewhere for the next one; when the
#             next part uses a value it set, its own tasks are left out (the next part's tasks
#             already go there).
parts:
  # --- main structures ---
  goToLoc:
    tasks: [[go_to_location, [$loc_or_room]]]
    sets: {place: $loc_or_room}
    prepares: true
  takeObjFromPlcmt:
    tasks: [[update_object_location, [$obj_or_cat, $plcmt]], [get_object, [$obj_or_cat, $plcmt]]]
    sets: {object: $obj_or_cat}
  findPrsInRoom:
    tasks: [[find_person_in_room, [man, $room, $gesture_or_pose_person]]]
    sets: {person: man}
  findObjInRoom:
    tasks: [[update_object_location, [$obj_or_cat, $room]], [get_object, [$obj_or_cat, $room]]]
    sets: {object: $obj_or_cat}
  meetPrsAtBeac:
    tasks: [[meet_person, [$name, $room]]]
    sets: {person: $name}
  countObjOnPlcmt:
    tasks: [[count_objects, [$cat_plur, $plcmt]]]
  countPrsInRoom:
    tasks: [[count_people, [$room, $gesture_or_pose_persons]]]
  tellPrsInfoInLoc:
    tasks: [[tell_person_info, [$person_info, $in_room_or_at_loc]]]
  tellObjPropOnPlcmt:
    tasks: [[tell_extreme_object, [$obj_comp, $plcmt]]]
  talkInfoToGestPrsInRoom:
    tasks: [[find_person_in_room, [man, $room, $gesture_person]], [wait_for_user_instruction, [$talk]]]
  answerToGestPrsInRoom:
    tasks: [[find_person_in_room, [man, $room, $gesture_person]], [wait_for_user_instruction, [$question]]]
  followNameFromBeacToRoom:
    tasks: [[find_person_in_room, [$name, $loc]], [follow_person, [$name, $room]]]
  guideNameFromBeacToBeac:
    tasks: [[find_person_in_room, [$name, $loc]], [guide_person, [$name, $loc_or_room]]]
  guidePrsFromBeacToBeac:
    tasks: [[find_person_in_room, [man, $loc, $gesture_or_pose_person]], [guide_person, [man, $loc_or_room]]]
  guideClothPrsFromBeacToBeac:
    tasks: [[find_person_in_room, [man, $loc, $colour_garment]], [guide_person, [man, $loc_or_room]]]
  bringMeObjFromPlcmt:
    tasks: [[update_object_location, [$obj, $plcmt]], [get_object, [$obj, $plcmt]],
            [save_position, [current_loc]], [deliver_in_position, [$obj, current_loc]]]
  tellCatPropOnPlcmt:
    tasks: [[tell_extreme_object, [$obj_comp, $plcmt, $cat_sing]]]
  greetClothDscInRm:
    tasks: [[find_person_in_room, [man, $room, $colour_garment]], [greet_person, [man]]]
    sets: {person: man}
  greetNameInRm:
    tasks: [[find_person_in_room, [$name, $room]], [greet_person, [$name]]]
    sets: {person: $name}
  meetNameAtLocThenFindInRm:
    tasks: [[meet_person, [$name, $loc]], [find_person_in_room, [$name, $room]]]
  countClothPrsInRoom:
    tasks: [[count_people, [$room, $colour_garments]]]
  tellPrsInfoAtLocToPrsAtLoc:
    tasks: [[tell_person_info, [$person_info, $loc, $loc2]]]
  followPrsAtLoc:
    tasks: [[find_person_in_room, [man, $in_room_or_at_loc, $gesture_or_pose_person]], [follow_person, [man]]]
  # --- follow-ups ---
  findObj:
    tasks: [[update_object_location, [$obj_or_cat, "@place"]], [get_object, [$obj_or_cat, "@place"]]]
    sets: {object: $obj_or_cat}
  findPrs:
    tasks: [[find_person_in_room, [man, "@place", $gesture_or_pose_person]]]
    sets: {person: man}
  meetName:
    tasks: [[meet_person, [$name, "@place"]]]
    sets: {person: $name}
  placeObjOnPlcmt:
    tasks: [[put_object_in_location, [$plcmt2, "@object"]]]
  deliverObjToMe:
    tasks: [[save_position, [current_loc]], [deliver_in_position, ["@object", current_loc]]]
  deliverObjToPrsInRoom:
    tasks: [[find_person_in_room, [man, $room, $gesture_or_pose_person]], [handover_object, ["@object"]]]
  deliverObjToNameAtBeac:
    tasks: [[find_person_in_room, [$name, $room]], [handover_object, ["@object"]]]
  putObjInTrash:
    tasks: [[put_object_in_location, ["@trash", "@object"]]]
  talkInfo:
    tasks: [[wait_for_user_instruction, [$talk]]]
  answerQuestion:
    tasks: [[wait_for_user_instruction, [$question]]]
  followPrs:
    tasks: [[follow_person, ["@person"]]]
  followPrsToRoom:
    tasks: [[follow_person, ["@person", $loc2_or_room2]]]
  guidePrsToBeacon:
    tasks: [[guide_person, ["@person", $loc2_or_room2]]]
  takeObj:
    tasks: []     # the find before it takes the object: "find a coke ... then take it"

# How the generator draws (the later revision of the official generator): a category, people or
# objects, with equal chance; then a main structure of that category (goToLoc is both) by these
# weights (a structure not listed: 1; answerToGestPrsInRoom, which the later revision dropped,
# 1); then each follow-up slot's follow-ups with equal chance (after goToLoc: people findPrs or
# meetName, objects findObj; putObjInTrash only in an arena with a trash bin).
weights:
  people: {goToLoc: 8, talkInfoToGestPrsInRoom: 6, findPrsInRoom: 4, meetPrsAtBeac: 4, greetNameInRm: 4}
  objects: {goToLoc: 4, takeObjFromPlcmt: 2, findObjInRoom: 2}
at_loc:
  people: [findPrs, meetName]
  objects: [findObj]
