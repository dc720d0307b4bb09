# Questions and requests the robot understands whenever it listens (the
# Open Challenge, thesis section 5.1.3): questions about its world, about
# itself, the arena's questions, asking for the plan, checking a belief, the
# confirmation words and the end of a session. Kept apart from the command
# templates (templates.yaml): a sentence is first tried here, and only when
# no request template fits is it read as a command.
#
# A template lists:
#   name      the template's name (shown in traces and errors)
#   request   what the robot is asked: the kind of request (one of
#             interpretation.requests.REQUEST_KINDS) and its params, where
#             -slot- is the arena name the slot resolved to
#   patterns  sentences that say it, lower case, without punctuation; {slot}
#             stands for a name of the arena, (a|b) for alternatives and
#             [word] for an optional word
#   slots     for each {slot}: the arena kinds it accepts (room, placement,
#             beacon, object, category, person), `says` (how to name it to
#             a person) and `optional: true` when a pattern may leave it out
#
# Before matching, "robot", "please", "hey", "can you tell me", a final "?"
# and articles inside slots are dropped. When a pattern fits but a slot names
# nothing of the arena, the robot says so ("I know no object called
# 'sushi'."), which is the request's interpretation error.

templates:
  - name: confirm_yes
    request: [confirm, ["yes"]]
    patterns: ["yes", "yes [it] is", "that is right", "correct", "yes please", "affirmative"]

  - name: confirm_no
    request: [confirm, ["no"]]
    patterns: ["no", "no [it] is not", "that is wrong", "wrong", "negative"]

  - name: end_session
    request: [end_session, []]
    patterns: ["that is all", "that's all", "nothing else", "no more commands", "goodbye",
               "we are done", "that will be all", "stop the session"]

  - name: explain_plan
    request: [explain_plan, []]
    patterns: ["explain the plan", "explain your plan", "explain it", "what will you do",
               "what are you going to do", "what is the plan", "what is your plan",
               "tell me the plan", "tell me your plan", "how will you do it"]

  - name: verify_holder
    request: [verify_holder, ["-object-", "-person-"]]
    patterns: ["is {object} with {person}", "does {person} have {object}",
               "(verify|check) that {person} has {object}", "(verify|check) whether {person} has {object}",
               "(verify|check) if {person} has {object}", "(verify|check) that {object} is with {person}",
               "has {person} got {object}", "did {person} get {object}"]
    slots:
      object: {kinds: [object], says: object}
      person: {kinds: [person], says: person}

  - name: verify_location
    request: [verify_location, ["-object-", "-place-"]]
    patterns: ["is {object} (on|in|at) {place}", "(verify|check) that {object} is (on|in|at) {place}",
               "(verify|check) whether {object} is (on|in|at) {place}",
               "(verify|check) if {object} is (on|in|at) {place}"]
    slots:
      object: {kinds: [object], says: object}
      place: {kinds: [placement, room], says: place}

  - name: where_is
    request: [where_is, ["-thing-"]]
    patterns: ["where is {thing}", "where are {thing}", "do you know where {thing} is",
               "where did you (put|leave) {thing}", "where can i find {thing}", "where did you see {thing}"]
    slots:
      thing: {kinds: [object, person], says: object or person}

  - name: who_has
    request: [who_has, ["-object-"]]
    patterns: ["who has {object}", "who (got|took) {object}", "who did you give {object} to"]
    slots:
      object: {kinds: [object], says: object}

  - name: what_is_at
    request: [what_is_at, ["-place-"]]
    patterns: ["what is (on|in|at) {place}", "what (is there|do you see|did you see|have you seen) (on|in|at) {place}",
               "what objects are (on|in|at) {place}", "what (things|objects) (are there|did you see) (on|in|at) {place}",
               "tell me what is (on|in|at) {place}"]
    slots:
      place: {kinds: [placement, room], says: place}

  - name: how_many_people
    request: [how_many_people, ["-room?-"]]
    patterns: ["how many people (do you see|did you see|have you seen|are there|can you see|do you know) [in {room}]",
               "how many people are (in|at) {room}", "how many persons (do you see|are there) [in {room}]"]
    slots:
      room: {kinds: [room], says: room, optional: true}

  - name: describe_what_you_see
    request: [describe_what_you_see, []]
    patterns: ["describe what you see", "describe what you saw", "what do you see", "what did you see",
               "what can you see", "tell me what you see", "describe the scene", "describe your surroundings"]

  - name: about_person
    request: [about_person, ["-person-"]]
    patterns: ["what do you know about {person}", "tell me about {person}", "who is {person}",
               "what can you tell me about {person}"]
    slots:
      person: {kinds: [person], says: person}

  - name: uncertain
    request: [uncertain, []]
    patterns: ["what are you (unsure|not sure|uncertain) about", "what do you (doubt|not know for sure)",
               "which beliefs are (old|uncertain)"]

  - name: robot_fact_time
    request: [robot_fact, [the_time]]
    patterns: ["what time is it", "what is the time", "tell me the time", "do you know the time"]

  - name: robot_fact_date
    request: [robot_fact, [the_date]]
    patterns: ["what day is (it|today) [today]", "what is the date [today]", "what is today's date",
               "tell me the date", "what is the day today", "what day is it"]

  - name: robot_fact_tomorrow
    request: [robot_fact, [what_day_is_tomorrow]]
    patterns: ["what day is tomorrow", "what is the date tomorrow", "what will tomorrow be"]

  - name: robot_fact_day_of_week
    request: [robot_fact, [the_day_of_the_week]]
    patterns: ["what day of the week is it [today]", "tell me the day of the week"]

  - name: robot_fact_day_of_month
    request: [robot_fact, [the_day_of_the_month]]
    patterns: ["what day of the month is it [today]", "tell me the day of the month"]

  - name: robot_fact_name
    request: [robot_fact, [your_name]]
    patterns: ["what is your name", "who are you", "what are you called", "tell me your name"]

  - name: robot_fact_team
    request: [robot_fact, [the_name_of_your_team]]
    patterns: ["what is (the name of your team|your team's name|your teams name|your team)",
               "which team are you from", "what team are you (from|in)", "tell me the name of your team"]

  - name: robot_fact_country
    request: [robot_fact, [your_teams_country]]
    patterns: ["where are you from", "what is your team's country", "which country are you from",
               "where is your team from"]

  - name: robot_fact_affiliation
    request: [robot_fact, [your_teams_affiliation]]
    patterns: ["what is your team's affiliation", "where do you (work|come from)", "who built you",
               "what is your lab", "which lab are you from"]

  - name: robot_fact_about_yourself
    request: [robot_fact, [something_about_yourself]]
    patterns: ["tell me something about yourself", "tell me about yourself", "introduce yourself"]

  - name: robot_fact_joke
    request: [robot_fact, [a_joke]]
    patterns: ["tell me a joke", "tell a joke", "say something funny"]
