# Interpretation templates (thesis section 3.1.3, figure 3-3), as data.
#
# A command is cut into clauses, one action each (see syntax.py). Every
# clause is compared with every template whose verb fits; the best score
# wins. A template lists:
#
#   params: the expected syntactic structure, in order. Each param is a slot:
#     slot      its name; the conceptual dependency refers to it as -Name-
#     syntax    vrb | noun | prep | pron, or "context" for a slot that is
#               never said and always comes from an earlier clause
#     verbs     for vrb: the verb classes it accepts (data/lexicon.yaml)
#     types     for noun: the noun types it accepts
#     words     the keywords it accepts (prep, pron, or particular nouns)
#     not_words keywords it refuses
#     optional  true: the clause may leave it out (costs nothing)
#     context   when the clause does not say it, take it from what an earlier
#               clause of the command provided under this key (an implicit
#               argument: "go to the bar, ... hand it to emma" -> at the bar)
#     refers    a pronoun standing for what an earlier clause provided ("it"
#               -> the object taken before, "her" -> the person found before)
#     says      how to name this slot to a person in an error message
#     missing   what the robot says it did not understand when it is absent
#     weight    its share of the score (default: vrb, noun, pron, context 1;
#               prep 0.5)
#     described for a person: true takes only a described person ("the person raising
#               their left arm", one keyword), false never one
#   -Slot+- in a task's params: the description the slot's keyword carries (a gesture or
#     posture, or a colour and a garment), nothing when it carries none.
#   conceptual_dependency: the tasks the template produces, thesis style:
#     [action_type, [params]]; -Slot- is the slot's keyword, -Slot?- the same
#     but left out when the slot is empty; other words are literal.
#   provides: what this clause offers later clauses (key: -Slot-).
#   structure, follow_up: the 2024-2026 command set's structure (main) or follow-up this
#     clause is (`--json` names them: takeObjFromPlcmt+deliverObjToMe); a map chooses by the
#     match, its first key that holds: a slot name (that slot was said), `described` (a
#     described person was said), `clothes` (described by clothes), a noun type of a said
#     slot, `default`. `joins: NAME`: with the clause before, this one is the structure NAME.
#     A pronoun (`refers`) is not an implicit argument: it absorbs nothing.
#   absorbable: true for a clause that only prepares a later one (going to a
#     place, finding a person): when the very next clause takes an implicit
#     argument from it, its own tasks are dropped — the next clause's tasks
#     already include them (the thesis's "go to the kitchen and look for the
#     coke" -> update_object_location coke kitchen, get_object coke kitchen).
#
# Scoring: score = matched weight / (matched weight + weight of the clause's
# tokens no slot used; unknown words 1, a spare preposition 0.25). A clause's
# best template must score at least `threshold`; among equal scores the one
# that used more of the command (higher matched weight) wins; equal score and
# weight with different tasks is an ambiguity, hence an interpretation error (as is another
# reading with other tasks within `ambiguity_margin` of the best).

threshold: 0.75
# another reading of the clause with other tasks that scores within this much of the best (and
# at least the threshold) makes the clause ambiguous: an error, never a guess between the two
ambiguity_margin: 0.1
# what a provided key's companions are: a clause that provides `person` (a new person to deal
# with) without saying where they are or how they were met leaves nothing of the person before
tied:
  person: [person_place, met]
# a task list with one of these words among its params begins with these tasks: the command
# left something unsaid that only the operator can tell (2016 Category III "guide him to the
# room": the robot asks which room before it starts)
first:
  room: [[ask_operator, [room]]]
leftover_weight: {unk: 1.0, noun: 1.0, vrb: 1.0, pron: 1.0, prep: 0.25}

templates:
  - name: go_to_place
    structure: goToLoc
    description: go to a room, a placement or a beacon
    params:
      - {slot: Action_go, syntax: vrb, verbs: [goto]}
      - {slot: To, syntax: prep, words: [to, into, in, inside], optional: true}
      - {slot: Place, syntax: noun, types: [room, placement, beacon], says: place,
         missing: where to go}
    conceptual_dependency:
      - [go_to_location, [-Place-]]
    provides: {place: -Place-}
    absorbable: true

  - name: take_object_from
    structure: takeObjFromPlcmt
    description: take an object from a placement (or the place the robot was sent to)
    params:
      - {slot: Action_take, syntax: vrb, verbs: [take]}
      - {slot: Object, syntax: noun, types: [object, category], says: object, missing: what to take}
      - {slot: From, syntax: prep, words: [from, on, in, at, off], optional: true}
      - {slot: Source, syntax: noun, types: [placement, room, beacon], context: place,
         says: placement, missing: where to take it from}
    conceptual_dependency:
      - [update_object_location, [-Object-, -Source-]]
      - [get_object, [-Object-, -Source-]]
    provides: {object: -Object-}

  - name: take_object
    description: take an object whose place was not said (the robot asks for it)
    params:
      - {slot: Action_take, syntax: vrb, verbs: [take]}
      - {slot: Object, syntax: noun, types: [object], says: object, missing: what to take}
    conceptual_dependency:
      - [get_object, [-Object-]]
    provides: {object: -Object-}

  - name: find_object_in
    structure: findObjInRoom
    follow_up: findObj
    description: look for an object in a room or on a placement, and take it
    params:
      - {slot: Action_find, syntax: vrb, verbs: [find]}
      - {slot: Object, syntax: noun, types: [object, category], says: object, missing: what to look for}
      - {slot: In, syntax: prep, words: [in, on, at, from], optional: true}
      - {slot: Place, syntax: noun, types: [room, placement, beacon], context: place,
         says: room, missing: where to look}
    conceptual_dependency:
      - [update_object_location, [-Object-, -Place-]]
      - [get_object, [-Object-, -Place-]]
    provides: {object: -Object-}

  - name: find_object
    description: look for an object whose place was not said
    params:
      - {slot: Action_find, syntax: vrb, verbs: [find]}
      - {slot: Object, syntax: noun, types: [object], says: object, missing: what to look for}
    conceptual_dependency:
      - [get_object, [-Object-]]
    provides: {object: -Object-}

  - name: find_person
    description: find a person (anyone) in a room or at a beacon
    params:
      - {slot: Action_find, syntax: vrb, verbs: [find]}
      - {slot: Person, syntax: noun, types: [person], words: [man], says: person, described: false}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], context: place,
         says: room, missing: where to look for the person}
    conceptual_dependency:
      - [find_person_in_room, [-Place-]]
    provides: {person: -Person-, person_place: -Place-}
    absorbable: true

  - name: find_named_person
    description: find a named person (or the calling person) in a room or at a beacon
    params:
      - {slot: Action_find, syntax: vrb, verbs: [find]}
      - {slot: Person, syntax: noun, types: [person], not_words: [man], says: person}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], context: place,
         says: room, missing: where to look for -Person-}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-]]
    provides: {person: -Person-, person_place: -Place-}
    absorbable: true

  - name: talk
    follow_up: {question: answerQuestion, default: talkInfo}
    description: say something or answer a question (to the person found, or the operator)
    params:
      - {slot: Action_talk, syntax: vrb, verbs: [speak, answer]}
      - {slot: Listener, syntax: pron, words: [her, him, them, me], optional: true}
      - {slot: Info, syntax: noun, types: [information, question], says: thing to say,
         missing: what to say}
    conceptual_dependency:
      - [wait_for_user_instruction, [-Info-]]

  - name: follow_person
    description: follow the person found before (to a room, if said)
    params:
      - {slot: Action_follow, syntax: vrb, verbs: [follow]}
      - {slot: Person, syntax: pron, words: [her, him, them], refers: person, says: person,
         missing: whom to follow}
      - {slot: PersonPlace, syntax: context, context: person_place,
         missing: where that person is}
      - {slot: To, syntax: prep, words: [to, into], optional: true}
      - {slot: Destination, syntax: noun, types: [room, placement, beacon], optional: true,
         says: room}
    conceptual_dependency:
      - [update_object_location, [-Person-, -PersonPlace-]]
      - [get_object, [-Person-, "-Destination?-"]]

  - name: deliver_to_me
    follow_up: deliverObjToMe
    description: bring the object taken before back to the operator
    params:
      - {slot: Action_deliver, syntax: vrb, verbs: [deliver]}
      - {slot: Object, syntax: pron, words: [it], refers: object, missing: what to bring}
      - {slot: To, syntax: prep, words: [to], optional: true}
      - {slot: Me, syntax: pron, words: [me], missing: to whom}
    conceptual_dependency:
      - [save_position, [current_loc]]
      - [deliver_in_position, [-Object-, current_loc]]

  - name: deliver_to_person
    description: hand the object taken before to a person in a room or at a beacon
    params:
      - {slot: Action_deliver, syntax: vrb, verbs: [deliver]}
      - {slot: Object, syntax: pron, words: [it], refers: object, missing: what to bring}
      - {slot: To, syntax: prep, words: [to], optional: true}
      - {slot: Person, syntax: noun, types: [person], says: person, missing: to whom}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], context: place,
         says: room, missing: where to find -Person-}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
      - [handover_object, [-Object-]]
    follow_up: {described: deliverObjToPrsInRoom, default: deliverObjToNameAtBeac}
    provides: {person: -Person-, met: -Person-}   # "..., and follow her": the one handed it

  - name: bring_me_object_from
    structure: bringMeObjFromPlcmt
    description: fetch a named object from a placement and bring it to the operator ("bring me the soup from the desk")
    params:
      - {slot: Action_deliver, syntax: vrb, verbs: [deliver]}
      - {slot: Me, syntax: pron, words: [me]}
      - {slot: Object, syntax: noun, types: [object, category], says: object, missing: what to bring}
      - {slot: From, syntax: prep, words: [from, on, in, at, off], optional: true}
      - {slot: Source, syntax: noun, types: [placement, room, beacon], context: place,
         says: placement, missing: where to take it from}
    conceptual_dependency:
      - [update_object_location, [-Object-, -Source-]]
      - [get_object, [-Object-, -Source-]]
      - [save_position, [current_loc]]
      - [deliver_in_position, [-Object-, current_loc]]
    provides: {object: -Object-}

  - name: bring_me_object
    description: fetch a named object whose place was not said (the robot asks) and bring it to the operator
    params:
      - {slot: Action_deliver, syntax: vrb, verbs: [deliver]}
      - {slot: Me, syntax: pron, words: [me]}
      - {slot: Object, syntax: noun, types: [object, category], says: object, missing: what to bring}
    conceptual_dependency:
      - [get_object, [-Object-]]
      - [save_position, [current_loc]]
      - [deliver_in_position, [-Object-, current_loc]]
    provides: {object: -Object-}

  - name: bring_object_to_person
    description: fetch a named object (from a placement, if said) and hand it to a person in a room or at a beacon
    params:
      - {slot: Action_deliver, syntax: vrb, verbs: [deliver]}
      - {slot: Object, syntax: noun, types: [object], says: object, missing: what to bring}
      - {slot: To, syntax: prep, words: [to], optional: true}
      - {slot: Person, syntax: noun, types: [person], says: person, missing: to whom}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], context: place,
         says: room, missing: where to find -Person-}
    conceptual_dependency:
      - [get_object, [-Object-]]
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
      - [handover_object, [-Object-]]
    provides: {object: -Object-, person: -Person-, met: -Person-}

  - name: deliver_to_placement
    follow_up: placeObjOnPlcmt
    description: put the object taken before on a placement
    params:
      - {slot: Action_place, syntax: vrb, verbs: [deliver, place]}
      - {slot: Object, syntax: pron, words: [it], refers: object, missing: what to put there}
      - {slot: On, syntax: prep, words: [to, on, onto, in, at, into], optional: true}
      - {slot: Place, syntax: noun, types: [placement, room], says: placement,
         missing: where to put it}
    conceptual_dependency:
      - [put_object_in_location, [-Place-, -Object-]]

  - name: move_object
    description: put a named object (or one of a category) on a placement, fetching it first (2016 "place a coke on the bookcase")
    params:
      - {slot: Action_place, syntax: vrb, verbs: [deliver, place]}
      - {slot: Object, syntax: noun, types: [object, category], says: object, missing: what to put there}
      - {slot: On, syntax: prep, words: [on, onto, in, at, into]}
      - {slot: Place, syntax: noun, types: [placement, room], says: placement,
         missing: where to put it}
    conceptual_dependency:
      - [get_object, [-Object-]]
      - [put_object_in_location, [-Place-, -Object-]]
    provides: {object: -Object-}

  # --- the 2024-2026 command set (data/gpsr2024/command_set.yaml): people described by
  # gesture, posture or clothes, meeting, greeting, guiding, counting, comparing ---

  - name: find_described_person
    description: find a person described by gesture, posture or clothes in a room or at a place
    structure: findPrsInRoom
    follow_up: findPrs
    params:
      - {slot: Action_find, syntax: vrb, verbs: [find]}
      - {slot: Person, syntax: noun, types: [person], words: [man], described: true, says: person}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], context: place,
         says: room, missing: where to look for the person}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
    provides: {person: -Person-, met: -Person-}

  - name: take_found_object
    description: take the object found before (the find already takes it)
    follow_up: takeObj
    params:
      - {slot: Action_take, syntax: vrb, verbs: [take]}
      - {slot: Object, syntax: pron, words: [it], refers: object, missing: what to take}
    conceptual_dependency: []

  - name: meet_person
    description: meet a named person in a room or at a place (find them and get to know them)
    structure: meetPrsAtBeac
    follow_up: meetName
    params:
      - {slot: Action_meet, syntax: vrb, verbs: [meet]}
      - {slot: Person, syntax: noun, types: [person], not_words: [man, man_call], says: person,
         missing: whom to meet}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], context: place,
         says: room, missing: where to meet -Person-}
    conceptual_dependency:
      - [meet_person, [-Person-, -Place-]]
    provides: {person: -Person-, met: -Person-}

  - name: find_them
    description: find the person met before somewhere else
    joins: meetNameAtLocThenFindInRm
    params:
      - {slot: Action_find, syntax: vrb, verbs: [find]}
      - {slot: Person, syntax: pron, words: [her, him, them], refers: person, says: person,
         missing: whom to find}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: room,
         missing: where to look for them}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-]]
    provides: {person: -Person-, met: -Person-}

  - name: follow_met_person
    description: follow the person found by description, met or greeted before (to a place, if said)
    follow_up: {Destination: followPrsToRoom, default: followPrs}
    params:
      - {slot: Action_follow, syntax: vrb, verbs: [follow]}
      - {slot: Person, syntax: pron, words: [her, him, them], refers: person, says: person,
         missing: whom to follow}
      - {slot: Met, syntax: context, context: met}
      - {slot: To, syntax: prep, words: [to, into], optional: true}
      - {slot: Destination, syntax: noun, types: [room, placement, beacon], optional: true,
         says: room}
    conceptual_dependency:
      - [follow_person, [-Person-, "-Destination?-"]]

  - name: guide_met_person
    description: guide the person found, met or greeted before to a place
    follow_up: guidePrsToBeacon
    params:
      - {slot: Action_guide, syntax: vrb, verbs: [guide]}
      - {slot: Person, syntax: pron, words: [her, him, them], refers: person, says: person,
         missing: whom to guide}
      - {slot: To, syntax: prep, words: [to, into], optional: true}
      - {slot: Destination, syntax: noun, types: [room, placement, beacon, exit, unknown_room],
         says: place,
         missing: where to take them}
    conceptual_dependency:
      - [guide_person, [-Person-, -Destination-]]

  - name: throw_in_trash
    description: throw the object taken before in the trash bin
    follow_up: putObjInTrash
    params:
      - {slot: Action_throw, syntax: vrb, verbs: [place], words: [throw], weight: 1.1}
      - {slot: Object, syntax: pron, words: [it], refers: object, missing: what to throw away}
      - {slot: In, syntax: prep, words: [in, into, to], optional: true}
      - {slot: Bin, syntax: noun, types: [trash_bin], says: trash bin, missing: where to throw it}
    conceptual_dependency:
      - [put_object_in_location, [-Bin-, -Object-]]

  - name: count_objects
    description: count the objects (of a category) on a placement and tell the operator
    structure: countObjOnPlcmt
    params:
      - {slot: Action_count, syntax: vrb, verbs: [count]}
      - {slot: Category, syntax: noun, types: [category], optional: true, says: category}
      - {slot: On, syntax: prep, words: [on, in, at], optional: true}
      - {slot: Placement, syntax: noun, types: [placement], says: placement,
         missing: where to count them}
    conceptual_dependency:
      - [count_objects, ["-Category?-", -Placement-]]

  - name: count_people
    description: count the people (described by gesture, posture or clothes) in a room and tell the operator
    structure: {clothes: countClothPrsInRoom, default: countPrsInRoom}
    params:
      - {slot: Action_count, syntax: vrb, verbs: [count]}
      - {slot: Person, syntax: noun, types: [person], words: [man], says: people}
      - {slot: In, syntax: prep, words: [in, at], optional: true}
      - {slot: Room, syntax: noun, types: [room], says: room, missing: where to count them}
      - {slot: Clothes, syntax: noun, types: [clothes], optional: true, says: clothes}
    conceptual_dependency:
      - [count_people, [-Room-, -Person+-, -Clothes+-]]

  - name: tell_person_info
    description: tell the operator the name, pose or gesture of the person in a room or at a place
    structure: tellPrsInfoInLoc
    params:
      - {slot: Action_tell, syntax: vrb, verbs: [speak]}
      - {slot: Me, syntax: pron, words: [me]}
      - {slot: Info, syntax: noun, types: [person_info], says: thing to tell}
      - {slot: Of, syntax: prep, words: [of], optional: true}
      - {slot: Person, syntax: noun, types: [person], words: [man], described: false, says: person}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: place,
         missing: where that person is}
    conceptual_dependency:
      - [tell_person_info, [-Info-, -Place-]]

  - name: tell_person_info_to_person
    description: tell the person at one place the name, pose or gesture of the person at another
    structure: tellPrsInfoAtLocToPrsAtLoc
    params:
      - {slot: Action_tell, syntax: vrb, verbs: [speak]}
      - {slot: Info, syntax: noun, types: [person_info], says: thing to tell}
      - {slot: Of, syntax: prep, words: [of], optional: true}
      - {slot: Person, syntax: noun, types: [person], words: [man], described: false, says: person}
      - {slot: At, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: place,
         missing: where that person is}
      - {slot: To, syntax: prep, words: [to]}
      - {slot: Listener, syntax: noun, types: [person], words: [man], described: false,
         says: person, missing: to whom}
      - {slot: At2, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: ListenerPlace, syntax: noun, types: [room, beacon, placement], says: place,
         missing: where the person to tell is}
    conceptual_dependency:
      - [tell_person_info, [-Info-, -Place-, -ListenerPlace-]]

  - name: tell_extreme_object
    description: tell the operator which object (of a category) on a placement is the biggest, heaviest, ...
    structure: {Category: tellCatPropOnPlcmt, default: tellObjPropOnPlcmt}
    params:
      - {slot: Action_tell, syntax: vrb, verbs: [speak]}
      - {slot: Me, syntax: pron, words: [me], optional: true}
      - {slot: Comparison, syntax: noun, types: [comparison], says: comparison}
      - {slot: Category, syntax: noun, types: [category], optional: true, says: category}
      - {slot: On, syntax: prep, words: [on, in, at], optional: true}
      - {slot: Placement, syntax: noun, types: [placement], says: placement,
         missing: where to compare the objects}
    conceptual_dependency:
      - [tell_extreme_object, [-Comparison-, -Placement-, "-Category?-"]]

  - name: talk_to_described_person
    description: say something to a person described by gesture or posture in a room or at a place
    structure: talkInfoToGestPrsInRoom
    params:
      - {slot: Action_talk, syntax: vrb, verbs: [speak]}
      - {slot: Info, syntax: noun, types: [information], says: thing to say, missing: what to say}
      - {slot: To, syntax: prep, words: [to]}
      - {slot: Person, syntax: noun, types: [person], words: [man], described: true, says: person}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: room,
         missing: where to look for the person}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
      - [wait_for_user_instruction, [-Info-]]

  - name: answer_described_person
    description: answer the question (or quiz) of a person described by gesture or posture
    structure: answerToGestPrsInRoom
    params:
      - {slot: Action_answer, syntax: vrb, verbs: [answer]}
      - {slot: Question, syntax: noun, types: [question], says: question}
      - {slot: Of, syntax: prep, words: [of, from, to]}
      - {slot: Person, syntax: noun, types: [person], words: [man], described: true, says: person}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: room,
         missing: where to look for the person}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
      - [wait_for_user_instruction, [-Question-]]

  - name: follow_named_person_from
    description: follow a named person from a place (to a room, if said)
    structure: followNameFromBeacToRoom
    params:
      - {slot: Action_follow, syntax: vrb, verbs: [follow]}
      - {slot: Person, syntax: noun, types: [person], not_words: [man, man_call], says: person}
      - {slot: From, syntax: prep, words: [from, at, in]}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: place,
         missing: where -Person- is}
      - {slot: To, syntax: prep, words: [to, into], optional: true}
      - {slot: Destination, syntax: noun, types: [room, placement, beacon], optional: true,
         says: room}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-]]
      - [follow_person, [-Person-, "-Destination?-"]]

  - name: follow_described_person
    description: follow a person described by gesture, posture or clothes in a room or at a place
    structure: followPrsAtLoc
    params:
      - {slot: Action_follow, syntax: vrb, verbs: [follow]}
      - {slot: Person, syntax: noun, types: [person], words: [man], described: true, says: person}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: place,
         missing: where that person is}
      - {slot: To, syntax: prep, words: [to, into], optional: true}
      - {slot: Destination, syntax: noun, types: [room, placement, beacon], optional: true,
         says: room}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
      - [follow_person, [-Person-, "-Destination?-"]]

  - name: guide_named_person
    description: guide a named person from a place to another
    structure: guideNameFromBeacToBeac
    params:
      - {slot: Action_guide, syntax: vrb, verbs: [guide]}
      - {slot: Person, syntax: noun, types: [person], not_words: [man, man_call], says: person}
      - {slot: From, syntax: prep, words: [from, at, in], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: place,
         missing: where -Person- is}
      - {slot: To, syntax: prep, words: [to, into]}
      - {slot: Destination, syntax: noun, types: [room, placement, beacon, exit, unknown_room],
         says: place,
         missing: where to take -Person-}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-]]
      - [guide_person, [-Person-, -Destination-]]

  - name: guide_described_person
    description: guide a person described by gesture, posture or clothes from a place to another
    structure: {clothes: guideClothPrsFromBeacToBeac, default: guidePrsFromBeacToBeac}
    params:
      - {slot: Action_guide, syntax: vrb, verbs: [guide]}
      - {slot: Person, syntax: noun, types: [person], words: [man], described: true, says: person}
      - {slot: From, syntax: prep, words: [from, at, in], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], says: place,
         missing: where that person is}
      - {slot: To, syntax: prep, words: [to, into]}
      - {slot: Destination, syntax: noun, types: [room, placement, beacon, exit, unknown_room],
         says: place,
         missing: where to take them}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
      - [guide_person, [-Person-, -Destination-]]

  - name: greet_person
    description: greet a named person, or one described by clothes, in a room or at a place
    structure: {described: greetClothDscInRm, default: greetNameInRm}
    params:
      - {slot: Action_greet, syntax: vrb, verbs: [greet]}
      - {slot: Person, syntax: noun, types: [person], not_words: [man_call], says: person,
         missing: whom to greet}
      - {slot: In, syntax: prep, words: [in, at, on, near, by], optional: true}
      - {slot: Place, syntax: noun, types: [room, beacon, placement], context: place,
         says: room, missing: where to look for -Person-}
    conceptual_dependency:
      - [find_person_in_room, [-Person-, -Place-, -Person+-]]
      - [greet_person, [-Person-]]
    provides: {person: -Person-, met: -Person-}
