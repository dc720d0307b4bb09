# Ground truth of generated commands: what each task rule of the grammars
# means, read from a command's DERIVATION (the rules and wildcard values that
# produced it), never from its text. Deliberately separate from the
# interpreter's templates (templates.yaml), which read the text: the tests
# compare the two, so they are not the interpreter checking itself.
#
# task_rules: grammar rule name -> cases; the first case whose `when` holds
# gives the tasks. The outermost task rule of a subtree counts (takefrom
# contains take: takefrom counts).
#   when:     wildcard kinds that must occur in the rule's subtree
#   when_text: words that must occur in the rule's subtree
#   obfuscated: wildcard kinds that must be obfuscated in the subtree (`{name?}`)
#   after:    the task rule right before must be one of these
#   tasks:    [action_type, [params]]; params:
#               $kind  the value of the first wildcard of that kind in the
#                      subtree (room, placement, beacon, object, name);
#                      $kind.2 the second. An obfuscated wildcard's value is
#                      what the command says (an object's category, a
#                      placement's room, `room`, `man` for "a person")
#               $info  what is to be said: the subtree's words without its
#                      verb rules ($vb...), lower case joined by '_'
#               @key   a value an earlier task rule set (see `sets`)
#               other  literal
#   sets:     values later task rules may refer to as @key
#   prepares: true for a rule that only gets the robot ready for the next one
#             (going to a place, finding a person). When the task rule right
#             after it uses a value it set, its own tasks are left out: the
#             next rule's tasks already contain them.
#
# first: a marker word the command leaves unknown -> the tasks a task list
# with that word among its params begins with (Category III "guide him to
# the room": which room, the robot asks before it starts).
first:
  room: [[ask_operator, [room]]]

task_rules:
  # --- 2015 Category II (the thesis grammar; text and SRGS share the names) ---
  goroom:
    - tasks: [[go_to_location, [$room]]]
      sets: {place: $room}
      prepares: true
  getobj:
    - tasks: [[update_object_location, [$object, $placement]], [get_object, [$object, $placement]]]
      sets: {object: $object}
  deliver:
    - when: [name, beacon]    # 2016: deliver it to {name} in the {beacon}
      tasks: [[find_person_in_room, [$name, $beacon]], [handover_object, ["@object"]]]
      sets: {person: $name}
    - when: [name]
      tasks: [[find_person_in_room, [$name, $room]], [handover_object, ["@object"]]]
    - when: [placement]
      tasks: [[put_object_in_location, [$placement, "@object"]]]
    - tasks: [[save_position, [current_loc]], [deliver_in_position, ["@object", current_loc]]]
  findobj:
    - tasks: [[update_object_location, [$object, "@place"]], [get_object, [$object, "@place"]]]
  findprs:
    - tasks: [[find_person_in_room, ["@place"]]]
      sets: {person: man, person_place: "@place"}
      prepares: true
  findprsat:
    - tasks: [[find_person_in_room, [$room]]]
      sets: {person: man, person_place: $room}
      prepares: true
  fndclprsat:
    - tasks: [[find_person_in_room, [man_call, $room]]]
      sets: {person: man_call, person_place: $room}
      prepares: true
  follow:
    - when: [name]            # 2016: follow {name} who is at the {beacon}
      tasks: [[find_person_in_room, [$name, $beacon]], [follow_person, [$name]]]
    - when: [room]
      tasks: [[update_object_location, ["@person", "@person_place"]], [get_object, ["@person", $room]]]
    - tasks: [[update_object_location, ["@person", "@person_place"]], [get_object, ["@person"]]]
  talk:
    - when: [question]
      tasks: [[wait_for_user_instruction, [a_question]]]
    - when_text: [answer]     # the SRGS grammar says "answer a question" in words
      tasks: [[wait_for_user_instruction, [a_question]]]
    - tasks: [[wait_for_user_instruction, [$info]]]

  # --- 2016 Leipzig Category I ---
  goplace:
    - tasks: [[go_to_location, [$placement]]]
      sets: {place: $placement}
      prepares: true
  gobeacon:
    - tasks: [[go_to_location, [$beacon]]]
      sets: {place: $beacon}
      prepares: true
  takefrom:
    - tasks: [[update_object_location, [$object, $placement]], [get_object, [$object, $placement]]]
      sets: {object: $object}
  take:
    - when: [placement]       # 2016 Category II/III: take the {object} from the {placement}
      tasks: [[update_object_location, [$object, $placement]], [get_object, [$object, $placement]]]
      sets: {object: $object}
    - tasks: [[update_object_location, [$object, "@place"]], [get_object, [$object, "@place"]]]
      sets: {object: $object}
  place:
    - tasks: [[put_object_in_location, [$placement, "@object"]]]
  delivme:
    - tasks: [[save_position, [current_loc]], [deliver_in_position, ["@object", current_loc]]]
  delivto:
    - tasks: [[find_person_in_room, [$name, "@place"]], [handover_object, ["@object"]]]
  delivat:
    - tasks: [[find_person_in_room, [$name, $beacon]], [handover_object, ["@object"]]]
  findpl:
    - tasks: [[find_person_in_room, [$name, $beacon]]]
      sets: {person: $name, person_place: $beacon}
  findp:
    - obfuscated: [name]      # 2016 Category III: find a person in the {beacon}
      tasks: [[find_person_in_room, [$beacon]]]
      sets: {person: man, person_place: $beacon}
    - when: [beacon]          # 2016 Category II/III: find {name} in the {beacon}
      tasks: [[find_person_in_room, [$name, $beacon]]]
      sets: {person: $name, person_place: $beacon}
    - tasks: [[find_person_in_room, [$name, "@place"]]]
      sets: {person: $name, person_place: "@place"}
  answer:
    - tasks: [[wait_for_user_instruction, [a_question]]]
  speak:
    - tasks: [[wait_for_user_instruction, [$info]]]

  # --- 2016 Leipzig Category II and III (rules Category I has too are above: take, findp,
  # deliver, follow, place, answer, speak, goplace). Category III says some wildcards vaguer
  # (`?`): the task list holds what was said, the executor finds out the rest. ---
  findor:
    - tasks: [[update_object_location, [$object, $room]], [get_object, [$object, $room]]]
      sets: {object: $object}
  moveobj:                    # place a {object} on the {placement}: fetch it first
    - tasks: [[get_object, [$object]], [put_object_in_location, [$placement, $object]]]
  deliverf:
    - tasks: [[find_person_in_room, [$name, $beacon]], [handover_object, ["@object"]]]
      sets: {person: $name}
  deliverm:
    - tasks: [[find_person_in_room, [$name, $beacon]], [handover_object, ["@object"]]]
      sets: {person: $name}
  findmp:
    - tasks: [[find_person_in_room, [$name, $beacon]]]
      sets: {person: $name, person_place: $beacon}
  findfp:
    - tasks: [[find_person_in_room, [$name, $beacon]]]
      sets: {person: $name, person_place: $beacon}
  findcp:
    - tasks: [[find_person_in_room, [man, $room, $gesture]]]
      sets: {person: man, person_place: $room}
  # a named person in a room, then "follow her": the thesis's follow (update_object_location
  # + get_object) replaces the find
  findpr:
    - tasks: [[find_person_in_room, [$name, $room]]]
      sets: {person: $name, person_place: $room}
      prepares: true
  findmpr:
    - tasks: [[find_person_in_room, [$name, $room]]]
      sets: {person: $name, person_place: $room}
      prepares: true
  findfpr:
    - tasks: [[find_person_in_room, [$name, $room]]]
      sets: {person: $name, person_place: $room}
      prepares: true
  followm:
    - after: [findpr, findmpr, findfpr]
      tasks: [[update_object_location, ["@person", "@person_place"]], [get_object, ["@person"]]]
    - tasks: [[follow_person, ["@person"]]]
  followf:
    - after: [findpr, findmpr, findfpr]
      tasks: [[update_object_location, ["@person", "@person_place"]], [get_object, ["@person"]]]
    - tasks: [[follow_person, ["@person"]]]
  # guide {name} from the {beacon} to the ({room} | {beacon} | exit); `exit`: the way out
  guide:
    - when: [room]
      tasks: [[find_person_in_room, [$name, $beacon]], [guide_person, [$name, $room]]]
    - when_text: [exit]
      tasks: [[find_person_in_room, [$name, $beacon]], [guide_person, [$name, exit]]]
    - tasks: [[find_person_in_room, [$name, $beacon]], [guide_person, [$name, $beacon.2]]]
  guidem:
    - when: [room]
      tasks: [[guide_person, ["@person", $room]]]
    - when_text: [exit]
      tasks: [[guide_person, ["@person", exit]]]
    - tasks: [[guide_person, ["@person", $beacon]]]
  guidef:
    - when: [room]
      tasks: [[guide_person, ["@person", $room]]]
    - when_text: [exit]
      tasks: [[guide_person, ["@person", exit]]]
    - tasks: [[guide_person, ["@person", $beacon]]]
