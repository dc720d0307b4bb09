# Rewording rules (see interpretation/rewording.py): a reworded command is rewritten, rule by
# rule in this order, into the wording the templates read. A rule sees the command in lower
# case, one space between words and marks ("who 's waving , please"), every arena name
# replaced by a placeholder that says only its kinds, so no rule can change a name.
#
#   name   what the rule does (`--json` lists the rules that fired)
#   style  the kind of rewording it undoes: noise (fillers, politeness, contractions, marks:
#          nothing is changed), casual_verb, question, relative, split, reorder, pronoun,
#          ellipsis, described
#   cost   how much less sure a reading is for this rule having fired, in [0, 1): the
#          reading's confidence is the product of (1 - cost); below 1 it is confirmed first
#   match  a Python regular expression, with these macros (a placeholder is Q, its number and
#          its kinds' letters, see KIND_LETTERS in rewording.py: Q3LB is a placement that is
#          also a beacon; the same name said twice is one placeholder twice; an article before
#          a name is left out):
#            {noun} any name; {person} a person (named, described or not); {named} a person
#            by name; {someone} a person with neither a name nor a description ("a person");
#            {described} a described person; {thing} an object or a category; {object}
#            {category}; {place} a room, placement, beacon, the exit or the trash; {room}
#            {placement} {location} (placement or beacon); {talk} a thing to say; {question}
#            {info} (name, pose, gesture); {comparison}; {look} a gesture, posture or clothes
#            said apart from a person; {pose} a gesture or posture; {worn} clothes
#            ("wearing a red shirt"); {verb} any verb of the lexicon; {v:CLASS} the lexicon's
#            verbs of that class; {gap} a stretch of words with no name and no sentence mark
#   to     the replacement (\1 ... for the groups)
#   words  instead of match/to: a table of single words and what they become
#   refuse instead of to: the command is not read, and this is the reason given
#
# A rule may move a placeholder, or say it again where the sentence left it understood
# ("take the mango and the kiwi from the desk"), but never drop one (only a person said
# without a name, as "that person" said again): a rewriting that does is not read.
#
# The rules come in two stages, split by the `stage: structure` line: the word rules first;
# then the command is tokenized again (words they joined may now be one name: "the person
# who is waving"), and the structure rules run over the new placeholders (once more when the
# first reading fails). A rule is tried only when its pattern's literal words are in the
# command (read from the pattern itself): a new rule needs nothing for that.
# Adding a rule: write it where its kind of rewording is, add the rewording it reads to a test
# (tests/interpretation/test_rephrased.py), and run the sets: none may give another plan.

rules:
  # -- noise: marks, fillers, contractions, politeness (cost 0) --------------------------------
  - {name: arrow, style: noise, match: " (?:- >|->|= >|=>|→) ", to: " to "}
  - {name: marks, style: noise, match: "(?:\\.\\.\\.+|…|!!+|\\?\\?+| -- | — | – | - )", to: " . "}
  - {name: ampersand, style: noise, match: " & ", to: " and "}
  - {name: quotes, style: noise, match: "(?:^| )[\"“”()\\[\\]](?= |$)", to: " "}
  - {name: hesitation, style: noise, match: "(?:^| )(?:u+m+|u+h+|uhm+|e+r+m*|hmm+|ah+|oh|eh|mmm+)(?: ,)?(?= |$)", to: " "}
  - name: opening
    style: noise
    match: "(?:^|(?<=[.;!?] ))(?:(?:(?:hey|hi|hello|okay|ok|alright|all right|so|well|right|now|excuse me|dear)(?: (?:robot|there|buddy|friend))?(?: ,)?|(?:listen|look) ,) )+"
    to: ""
  - {name: tag_question, style: noise, match: " (?:,)? ?(?:yeah|right|ok|okay|alright|all right|got it|will you|would you|can you|would ya|will ya|ya|thanks|please)(?= ?[?.!]? ?$)", to: " "}
  - {name: like_filler, style: noise, match: "(?:^|(?<=[ ,]))like ,", to: " "}
  - {name: filler_words, style: noise, match: "(?:^| )(?:' kay|'kay|okay|ok|alright|basically|actually|like , |you know ,?|i mean ,?)(?= |$)", to: " "}
  - {name: is_contraction, style: noise, match: "(?:^| )(who|what|it|there|that|where|here|he|she|this|which|how) 's(?= |$)", to: " \\1 is"}
  - {name: would_contraction, style: noise, match: " 'd(?= |$)", to: " would"}
  - {name: will_contraction, style: noise, match: " 'll(?= |$)", to: " will"}
  - {name: are_contraction, style: noise, match: " 're(?= |$)", to: " are"}
  - {name: am_contraction, style: noise, match: " 'm(?= |$)", to: " am"}
  - {name: have_contraction, style: noise, match: " 've(?= |$)", to: " have"}
  - {name: not_contraction, style: noise, match: "(?:^| )(?:ca|wo|do|does|did|could|would|should|is|are) n't(?= |$)", to: " not"}
  - {name: em, style: noise, match: "(?:^| )'em(?= |$)", to: " them"}
  - {name: person_is, style: noise, match: "({person}) 's(?= (?:in|at|on|by|near|inside|over|calling|waiting|standing|sitting|{look})\\b)", to: "\\1 is"}
  - {name: whoever, style: described, match: "\\b(?:whoever|whomever|anyone who|anybody who|someone who|somebody who|the one who|the one that|the person that) (?:is|'s)\\b", to: "the person who is"}
  - {name: whoever_2, style: described, match: "\\b(?:whoever|whomever)\\b", to: "the person"}
  - {name: dont, style: noise, match: "\\bdont\\b", to: "not"}
  - {name: why_not, style: noise, match: "\\bwhy not you\\b|\\bwhy (?:do|not) (?:not )?you\\b", to: ""}
  - {name: forget, style: noise, match: "\\bnot forget to\\b|\\bremember to\\b|\\bmake sure (?:to|that you|you)\\b|\\bbe sure to\\b", to: ""}
  - {name: negation, style: noise, match: "\\bnot\\b|\\bnever\\b|\\bnothing\\b|\\bno one\\b|\\bnobody\\b",
     refuse: "I can only do what a command asks for, not what it says not to do; please tell me what to do instead."}
  - name: i_would_like_a_thing
    style: noise
    match: "\\bi (?:would like|want|need|would love|would appreciate) (?:to have |to get )?((?:the|a|an|some) {thing})"
    to: "bring me \\1"
  - {name: can_i_have, style: noise, match: "\\b(?:can|could|may) i (?:have|get|please have|please get) ((?:the|a|an|some) {thing})", to: "bring me \\1"}
  - {name: appreciate_if, style: noise, match: "\\bi (?:would |will )?(?:really |kindly )?(?:appreciate it|appreciate|love it|like it|be grateful|be glad|be happy|be thankful) if you\\b|\\bi (?:would )?(?:kindly )?ask (?:that )?you(?: to)?\\b|\\bi ask (?:that )?you(?: to)?\\b|\\bi (?:would|will) ask you to\\b|\\bi ask you to\\b", to: ""}
  - {name: which_you_find, style: noise, match: "(?: ,)? (?:which|that) you (?:will|'ll|can|should|may|might|would) (?:find|see|spot|locate)(?= (?:on|in|at|inside)\\b)", to: ""}
  - {name: who_is_there_already, style: noise, match: "(?: ,)? (?:who|which|that) (?:is|should be|will be|must be|would be|'ll be|ought to be) (?:already |waiting )?there( ,)?", to: "\\1"}
  - {name: making_sure, style: noise, match: "(?: ,)? (?:making sure|and make sure|ensuring|so) (?:that )?(?:she|he|they|it) (?:arrives?|gets? there|is|are|gets? to (?:the )?\\w+) ?(?:safely|safe|ok|okay|in one piece|fine)?(?= ?[.!?]|$)", to: ""}
  - {name: all_the_way, style: noise, match: "\\ball the way\\b", to: ""}
  - {name: you_are_asked, style: noise, match: "\\byou (?:are|'re|were|have been) (?:asked|requested|required|expected|instructed|kindly asked|kindly requested) to\\b|\\byou (?:have|need|must|should|ought) to\\b", to: ""}
  - {name: it_would_be_nice, style: noise, match: "\\bit (?:would|will|'d) be (?:really |very |so |much )?(?:great|nice|helpful|lovely|good|wonderful|awesome|perfect|appreciated|fantastic|kind|brilliant) if you(?: could| would| can)?\\b", to: ""}
  - {name: to_begin, style: noise, match: "(?:^|(?<=[.;!?] ))(?:to begin|to start|to start with|first of all|first off|for starters|to begin with)(?: ,)?", to: ""}
  - {name: thereafter, style: noise, match: "\\b(?:thereafter|after which|and to finish|and conclude by|conclude by|to finish|to conclude|and finish by|finish by|and end by|end by)\\b(?: ,)?", to: " then "}
  - {name: thats_all, style: noise, match: "(?: ,| and)? (?:that is all|that is it|that 's all|that 's it|nothing else|and that is all)(?= ?[.!?]?$)", to: ""}
  - {name: participle_at, style: relative, match: "(?: ,)? (?:located|positioned|waiting|found|sitting over|standing over|hanging out) (at|in|by|near|on)\\b", to: " \\1"}
  - {name: once_you_have_both, style: noise, match: "\\b(?:once|when|after) you (?:have|'ve got|hold|have got) (?:both|them all|all of them|everything|both of them)(?: ,)?", to: " then "}
  - {name: follow_alone, style: noise, match: "\\bfollow(?= ?[.!?]?$)", to: "follow them"}
  - {name: thatd_be_great, style: noise, match: "(?: ,)? that (?:would|will) be (?:great|nice|perfect|lovely|awesome|helpful|ideal|good|appreciated|brilliant)(?= ?[.!?]? ?$)", to: ""}
  - name: request_frame
    style: noise
    match: "\\b(?:i (?:would|will|really) (?:like|love|want|need) (?:for )?you to|i (?:want|need) you to|i (?:would|will) like to ask you to|i am asking you to|i (?:would )?(?:love|appreciate) (?:it )?if you (?:could|would|can)|it would be (?:great|nice|helpful|lovely|good|wonderful|awesome|perfect) if you (?:could|would|can)|(?:do|would) you (?:think you )?(?:could|can|would) (?:you )?|do you think you (?:could|can)|(?:are|were|would you) (?:you )?(?:be )?able to|be able to|is it possible (?:for you )?to|would it be possible (?:for you )?to|(?:your|the) (?:task|job|mission|next task) (?:is|will be) to|i have a (?:task|job|request|favour|favor) for you ?[,:.]?|i need|go ahead and|see if you can|try to|try and|be so kind as to|be kind enough to|kindly|please|would you mind|do you mind|will you|would you|could you|can you|you could|you can|you should|you will|you must|you need to|you have to|i want|could|would)\\b"
    to: ""
  - {name: as_well, style: noise, match: "\\b(?:as well|too|also)(?= ?[,.;!?]|$)", to: ""}
  - {name: wherever, style: noise, match: "\\bwherever (?:she|he|they|them) (?:is |are )?(?:goes|go|going|walks|walk|walking|leads|lead|heads|head|headed)\\b|\\b(?:around|along)(?= ?[,.;!?]|$)", to: ""}
  - {name: for_now, style: noise, match: "\\b(?:if you (?:can|could|would|please|do not mind)|if possible|when you (?:can|get a chance|have a moment|have a second)|as soon as (?:you can|possible)|right away|right now|at once|for a moment|quickly|carefully|thanks|thank you|for me please|thanks a lot|cheers|immediately|now)\\b", to: ""}

  # -- pronouns -------------------------------------------------------------------------------
  - {name: them_for_things, style: pronoun, match: "({thing})((?:(?!Q\\d+[A-Z]*P)[^.;!?])*?)\\b(?:them|those|these|that one|this one)\\b", to: "\\1\\2it"}
  - {name: them_for_things_across, style: pronoun, cost: 0.01, match: "({thing})((?:(?!Q\\d+[A-Z]*P).)*?)\\b(?:them|those|these|that one|this one)\\b", to: "\\1\\2it"}
  - {name: she_he, style: pronoun, match: "\\b(?:she|he)\\b", to: "them"}

  # -- verb forms and casual verbs (cost 0: the same verb in other words) -----------------------
  - {name: followed_by, style: noise, match: "\\b(?:followed by|and after that|and afterwards)\\b|(?:,)? after which(?: you (?:should|can|will|must|need to|are to))?", to: " and then "}
  - name: verb_forms
    style: noise
    words: {bringing: bring, taking: take, getting: get, putting: put, placing: place,
            finding: find, locating: locate, searching: search, looking: look, telling: tell,
            saying: say, answering: answer, guiding: guide, escorting: escort, leading: lead,
            fetching: fetch, meeting: meet, greeting: greet, grabbing: grab, carrying: carry,
            delivering: deliver, giving: give, handing: hand, going: go, navigating: navigate,
            entering: enter, reaching: reach, moving: move, picking: pick, throwing: throw,
            counting: count, saluting: salute, grasping: grasp, introducing: introduce,
            heading: head, walking: walk, following: follow, dropping: drop, leaving: leave,
            returning: return, collecting: collect, retrieving: retrieve, obtaining: obtain,
            showing: show, accompanying: accompany, informing: inform, checking: check,
            taken: take, took: take, grasped: grasp, located: locate, looked: look, searched: search,
            carried: carry, handed: hand, placed: place, answered: answer, followed: follow, navigated: navigate,
            said: say, pulled: pull, fished: fish, greeted_them: greet, went_to: go, got: get, gotten: get, grabbed: grab, picked: pick,
            found: find, fetched: fetch, brought: bring, given: give, delivered: deliver,
            guided: guide, escorted: escort, met: meet, greeted: greet, reached: reach,
            gone: go, went: go, counted: count, told: tell, collected: collect,
            retrieved: retrieve, obtained: obtain, arrived: arrive}
  - {name: until_you_reach, style: casual_verb, match: "\\buntil (?:(?:you|she|he|they|them) (?:reach|reaches|get to|gets to|arrive at|arrives at|arrive in|arrives in|are in|is in|come to|comes to|enter|enters|have reached|has reached)|reaching|arriving at) ({place})", to: "to the \\1"}
  - {name: having_done, style: reorder, match: "\\bhaving (?=(?:{verb})\\b)", to: ""}
  - {name: begin_by, style: noise, match: "\\b(?:begin|start|kick off|start off) (?:by|with|off by) ", to: ""}
  - {name: done_so, style: noise, match: "\\b(?:once|when|after) (?:you )?(?:have |'ve )?(?:done|finished|completed|do) (?:so|that|this|it)\\b(?: ,)?|\\bafter (?:doing|finishing) (?:so|that|this)\\b(?: ,)?", to: " then "}
  - {name: once_more, style: noise, match: "\\b(?:once more|once again|again|one more time)(?= ?[,.;!?]|$| and| then)", to: ""}
  - {name: over_to, style: noise, match: "\\bover (?=to\\b|into\\b|on\\b|onto\\b|here\\b|from\\b)", to: ""}
  - {name: meet_up_with, style: noise, match: "\\bmeet up with\\b|\\bmeet with\\b", to: "meet"}
  - {name: off_to, style: noise, match: "(?:^|(?<=[.;!?] ))(?:off to|onward to|on to|now to)\\b", to: "go to"}
  - {name: crack_joke, style: noise, match: "\\b(?:crack|share|make) (?=(?:a )?joke\\b|Q\\d+T\\b)", to: "tell "}
  - {name: to_onto, style: noise, match: "\\bto (?=onto\\b|into\\b)", to: ""}
  - {name: once_found_bare, style: noise, match: "\\b(?:once|when) (?:found|located|spotted|met|find|locate|spot|meet)(?= ?[,.;]| then| and)(?: ,)?", to: " then "}
  - {name: their_question, style: noise, match: "\\b({question}) (?:that |which )?(?:they|them|she|he|her|him|the person|this person) (?:is |has |have |'s )?(?:get|got|have|has|ask|asks|will ask|give you|gives you|will give you|ask you|asks you|pose|poses|poses to you|may have|might have|would like to ask|wants to ask|want to ask)(?: for you| to you| you)?\\b", to: "\\1"}
  - {name: tell_me_the_number, style: noise, match: "(?: ,)? ?\\band (?:then )?(?:tell|give|report|say|let)(?: me| to me)?(?: know)? (?:the number|the count|the total|how many there are|how many|the result|the answer|what it is|which one it is|which it is|what you get|what you find|what you found|how many you find|how many you see|how many you count|what you counted)(?: to me)?(?: know)?\\b", to: ""}
  - {name: once_fetched_it, style: reorder, match: "\\b(?:once|after|when) (?:you )?(?:have )?(?:fetch|take|grab|get|pick up|find|found|got|fetched|taken|grabbed|picked up|collect|collected) (?:it|them)(?= ?[.?!]|$)", to: ""}
  - {name: pls, style: noise, match: "\\b(?:pls|plz|thx|ty)\\b", to: ""}
  - {name: first_then, style: noise, match: "\\bfirst(?: ,)? then\\b", to: ", then"}
  - {name: and_tell_me_at_end, style: noise, match: "(?: ,)? and (?:then )?(?:tell|let) me(?: know)?(?= ?[.!?]?$)", to: ""}
  - {name: posed_by, style: noise, match: "\\b(Q\\d+A) (?:posed|asked|given|set|put) by\\b", to: "\\1 of"}
  - {name: short_praise, style: noise, match: "([.!]) (?:easy|simple|cool|great|perfect|done|got it|thanks|cheers|that is it)(?= ?[.!?]? ?$)", to: "\\1"}
  - {name: somewhere, style: noise, match: "\\b(?:somewhere|around here|over there)\\b", to: ""}
  - {name: right_back, style: noise, match: "\\b(?:right )?back (?=on\\b|onto\\b|in\\b|into\\b)", to: ""}
  - {name: name_again, style: noise, match: "(Q\\d+[A-Z]+) (?:again|too|also|as well) (?=(?:in|at|on|from|by|near)\\b)", to: "\\1 "}
  - {name: once_inside, style: noise, match: "\\b(?:once|when) (?:you are |you 're )?(?:inside|in there|in)(?: ,)(?= )", to: " then "}
  - {name: and_once_arrived, style: noise, match: "(?: ,)? and (?:once|when|after) (?:you )?(?:have |are )?(?:arrive|arrived|get there|got there|there|reach it|reached it)(?: there)?(?: ,)?", to: " and then "}
  - {name: so_after_comma, style: noise, match: "(?:,|\\band) so\\b", to: ","}
  - {name: described_relative, style: described, match: "({person}) (?:who|that) (?:is|are) ({look})", to: "\\1 \\2"}
  - {name: the_one, style: described, match: "\\bthe one (?:who|that) (?:is|are) ({look})", to: "the person \\1"}
  - {name: dressed_in, style: described, match: "({person}) (?:dressed in|clad in|with|who has on|who has|who is wearing|that is wearing|sporting|in|wearing) (?:the |a |an )?({look}) ({look})", to: "\\1 wearing a \\2 \\3"}
  - {stage: structure}
  - {name: from_to_guide, style: reorder, cost: 0.03, match: "(?:^|(?<=[.;!?] ))from ({place}) to ({place})(?: :| ,| \\.)+ ({v:guide}) ({person})", to: "\\3 \\4 from \\1 to \\2"}
  - name: fronted_place
    style: reorder
    cost: 0.03
    match: "(^|[,.;!?] |\\band |\\bthen )(from|in|at|on|inside|off) ({place})(?: ,)? ((?:(?!Q\\d+[A-Z]*[POC])[^.;!?])*?)(Q\\d+[A-Z]*[POC][A-Z]*)"
    to: "\\1\\4\\5 \\2 the \\3"
  - {name: hop_in, style: casual_verb, match: "\\b(?:hop|pop|jump|step|head|go|get) in(?:to)?(?= Q\\d)", to: "go to"}
  - {name: get_yourself_to, style: casual_verb, match: "\\b(?:get|take|bring|drag) yourself (?:over )?to\\b", to: "go to"}
  - {name: return_to, style: casual_verb, match: "\\b(?:return|come back|go back|head back|get back|walk back) to\\b", to: "go to"}
  - {name: tag_along_after, style: casual_verb, match: "\\b(?:tag along|go|come|run|walk) after (her|him|them)\\b", to: "follow \\1"}
  - {name: stick_with, style: casual_verb, match: "\\b(?:stick with|stick close to|stay close to|keep close to|stay right behind|stick by)\\b", to: "follow"}
  - {name: dig_up, style: casual_verb, match: "\\b(?:dig up|dig out|rustle up|scare up|hunt up)\\b", to: "find"}
  - {name: move_it_to, style: casual_verb, match: "\\bmove (it|them) (?:to|onto|on|over to)\\b", to: "put \\1 on"}
  - {name: go_and, style: casual_verb, match: "\\b(?:go|come|head|run|hurry) (?:and |to |over and |over to )?(?=(?:find|locate|look for|search|fetch|get|grab|take|bring|meet|greet|follow|guide|tell|count|pick up|answer|check|see|introduce|say|ask|salute|put|place|drop|give|hand|deliver)\\b)", to: ""}
  - {name: go_to, style: casual_verb, match: "\\b(?:head|walk|drive|travel|proceed|move|run|hurry|come|go|get|roll|make your way|make way|pop|swing|wander|step|hop|zip|dash|rush|scoot)(?: (?:over|on over|back|straight|down|up|out|along|right|ahead|on|first|then|next|now))? (?:to|towards|toward|into|in to|inside)\\b", to: "go to"}
  - {name: go_there_to_do, style: casual_verb, match: "\\bgo to ({place}) (?:to|and) (?=(?:meet|find|greet|see|pick up|get|grab|take|fetch|answer|tell|count)\\b)", to: "go to \\1 and "}
  - {name: persons_question, style: casual_verb, match: "({person}) 's ({question})((?: (?:in|at|by) {place})?)", to: "\\2 of \\1\\3"}
  - {name: go_to_do, style: casual_verb, match: "\\bgo to (?=(?:find|locate|look|search|bring|take|get|grab|meet|greet|follow|guide|tell|answer|count|put|place|fetch)\\b)", to: ""}
  - {name: visit, style: casual_verb, match: "\\b(?:visit|swing by|stop by|drop by|pop by|pass by|drive to|hit)\\b(?= (?:the )?Q\\d)", to: "go to"}
  - {name: take_synonyms, style: casual_verb, match: "\\b(?:take hold of|get hold of|fish|pull|pluck|snatch|obtain|retrieve|collect|acquire|procure|snag|nab|lift|remove|pick out|secure)\\b", to: "take"}
  - {name: pick_it_up, style: casual_verb, match: "\\bpick ((?:the |a |an |some )?{thing}|it|them) up\\b", to: "pick up \\1"}
  - {name: take_it, style: casual_verb, match: "\\bpick up (it|them)\\b", to: "take \\1"}
  - {name: off_of, style: casual_verb, match: "\\b(?:off of|out of|from off|from on top of|from on|from inside|from within|from atop)\\b", to: "from"}
  - {name: get_me, style: casual_verb, match: "\\b(?:get|fetch|grab|hand|pass|take) me\\b", to: "bring me"}
  - {name: find_me, style: casual_verb, match: "\\bfind me\\b", to: "find"}
  - {name: bring_it_here, style: casual_verb, match: "\\b({v:deliver}) (it|them) (?:back )?(?:here|over here|to me here|back to me|to where i am)(?: to me)?\\b", to: "\\1 \\2 to me"}
  - {name: you_find_at, style: relative, cost: 0.01, match: "({person}|{thing}) (?:that |whom |who |which )?you (?:will |can |might )?(?:find|meet|see|locate|spot) ((?:in|at|on) {place})", to: "\\1 \\2"}
  - {name: you_find_them, style: pronoun, cost: 0.01, match: "\\b(Q\\d+PH) (?:that |whom |who )?you (?:will )?(?:find|found|meet|met|see|locate|saw|spot|spotted)\\b", to: "them"}
  - {name: run_it_to, style: casual_verb, match: "\\b(?:run|rush|whisk|zip|ferry|shuttle|carry) (it|them) (?:over |across )?to\\b", to: "bring \\1 to"}
  - {name: drop_off_with, style: casual_verb, match: "\\b(?:drop|leave|hand) (it|them) (?:off )?with\\b", to: "give \\1 to"}
  - {name: see_the, style: casual_verb, match: "(?:^|(?<=[,.;!?] ))(?:do you )?see (?=(?:{person}|{thing}))", to: "find "}
  - {name: hand_over, style: casual_verb, match: "\\b(?:hand|give|pass) (it|them|(?:the |a |an |some )?{thing}) over\\b", to: "give \\1"}
  - {name: hand_over_2, style: casual_verb, match: "\\b(?:hand over|pass|offer)\\b", to: "give"}
  - {name: bring_back, style: casual_verb, match: "\\b(?:bring|carry|take|return) (it|them) back\\b", to: "bring \\1"}
  - {name: return_it, style: casual_verb, match: "\\breturn (it|them)\\b", to: "bring \\1"}
  - {name: put_down, style: casual_verb, match: "\\b(?:put|place|drop|leave|set|lay|rest|position|deposit|drop off|stick|pop|plop|plonk) (it|them|(?:the |a |an |some )?{thing}) (?:down |off |back )?(?:on top of|on|onto|at|in|inside|into|over on)\\b", to: "put \\1 on"}
  - {name: move_thing, style: casual_verb, match: "\\b(?:move|relocate|transfer|shift) (?=(?:the |a |an |some )?{thing})", to: "put "}
  - {name: throw_away, style: casual_verb, match: "\\b(?:toss|dump|dispose of|discard|chuck|get rid of|throw away|throw out|bin) (it|them)(?: away| out)?\\b", to: "throw \\1"}
  - {name: toss_thing, style: casual_verb, match: "\\b(?:toss|dump|discard|chuck|throw away|throw out|bin|throw|dispose of|get rid of) ((?:some )?{thing})((?: (?:from|off|on|at) {place})?) (?:in|into|to) ({place})", to: "take \\1\\2 and throw it in \\3"}
  - {name: throw_it_away, style: casual_verb, match: "\\bthrow (it|them) (?:away|out)\\b", to: "throw \\1"}
  - {name: search_place_for, style: casual_verb, match: "\\b(?:search|check|look in|look around|look through|look around in|scan|inspect|explore) ({place}) (?:for|to find) ((?:the |a |an |some )?{noun})", to: "find \\2 in the \\1"}
  - {name: find_synonyms, style: casual_verb, match: "\\b(?:look around for|search around for|look out for|seek out|seek|track down|hunt for|hunt down|spot|search for|scan for|check for|look for|search|identify|detect|discover)\\b", to: "find"}
  - {name: let_know, style: casual_verb, match: "\\blet ({person}(?: (?:at|in|by) {place})?|them|her|him|me) know\\b", to: "tell \\1"}
  - {name: place_is_making, style: noise, match: "({place}) 's (?=making|doing|showing|in\\b)", to: "\\1 is "}
  - {name: inform, style: casual_verb, match: "\\b(?:inform|notify|share with|communicate to|explain to)\\b", to: "tell"}
  - {name: share, style: casual_verb, match: "\\b(?:share|mention|state|report|communicate|announce)\\b", to: "say"}
  - {name: respond, style: casual_verb, match: "\\b(?:respond to|reply to|answer to|give an answer to|provide an answer to)\\b", to: "answer"}
  - {name: greet_synonyms, style: casual_verb, match: "\\b(?:say hi to|say hey to|wave hi to|wave hello to|wave to|wave at|welcome|say good morning to|say good day to|give a greeting to|offer a greeting to|extend a greeting to)\\b", to: "greet"}
  - {name: follow_synonyms, style: casual_verb, match: "\\b(?:go after|tail|trail|tag along with|tag along behind|come along with|walk behind|stay behind|keep up with|stay with|shadow)\\b", to: "follow"}
  - {name: tag_along, style: casual_verb, match: "\\b(?:tag along|come along|follow along|go along)(?= to\\b| into\\b)", to: "follow them"}
  - {name: track_down, style: casual_verb, match: "\\b(?:track|hunt|seek) (her|him|them|it) (?:down|out)\\b", to: "find \\1"}
  - {name: show_the_way, style: casual_verb, match: "\\b(?:show|lead|take) ({person}|them|her|him) (?:the way )?(?:over |back |along )?(?:to|into|towards)\\b", to: "guide \\1 to"}
  - {name: guide_synonyms, style: casual_verb, match: "\\b(?:accompany|walk|usher|bring|conduct|direct|steer) ({person}|them|her|him)((?: (?:from|at|in) {place})?) (?:over |back |along )?(?:to|into|towards)\\b(?! me\\b)", to: "guide \\1\\2 to"}
  - {name: guide_from, style: casual_verb, match: "\\b(?:accompany|walk|usher|bring|conduct|direct|steer) ({person}) (from|at)\\b", to: "guide \\1 \\2"}
  - {name: greet_them, style: casual_verb, match: "\\b(?:introduce yourself|say hello|say hi)(?! to)\\b", to: "greet them"}
  - {name: answer_for_them, style: casual_verb, match: "\\banswer (?:the |a )?({question}) (?:for|from|of|to) (?:them|her|him)\\b", to: "answer \\1"}
  - {name: answer_their, style: casual_verb, match: "\\banswer (?:their|his|her) ({question})", to: "answer \\1"}
  - {name: say_to_them, style: casual_verb, match: "\\b(?:say|tell|speak) ({talk}) to (them|her|him)\\b", to: "tell \\2 \\1"}
  - {name: to_person_say, style: reorder, cost: 0.02, match: "(?:^|(?<=[.;!?] ))to ({person}(?: (?:in|at|by) {place})?)(?: ,)? (say|tell) ({talk})", to: "\\2 \\3 to \\1"}
  - {name: tell_person_talk, style: reorder, cost: 0.01, match: "\\b(?:tell|say) ((?:the |a |an )?{person}(?: (?:in|at|by|near) {place})?) ({talk})", to: "say \\2 to \\1"}
  - {name: tell_what_info, style: reorder, cost: 0.02, match: "\\btell ({person} (?:at|in|by) {place}) (?:what|which) ({info}) ({person} (?:at|in|by) {place}) (?:is|has) (?:making|doing|showing|in|taking)", to: "tell the \\2 of \\3 to \\1"}
  - {name: check_info_tell_me, style: question, cost: 0.02, match: "\\b(?:check|find out|see|look at|determine|get|learn|figure out) (?:what )?({info}) of ({person} (?:in|at|by) {place})(?: and (?:then )?(?:say|tell|report|give|share) (?:it|this|that) (?:to me|back to me|back))", to: "tell me the \\1 of \\2"}
  - {name: tell_person_info_to, style: reorder, cost: 0.02, match: "\\btell ({person} (?:at|in|by) {place}) ({info}) of ({person} (?:at|in|by) {place})", to: "tell the \\2 of \\3 to \\1"}
  - name: find_out_then_tell
    style: reorder
    cost: 0.02
    match: "\\b(?:find out|check|figure out|determine|learn|ask|get|see|look at|observe|ask for) (?:what )?({info}) (?:of )?({person} (?:at|in|by) {place}) (?:is making |is doing |is in |is showing |is |has )?(?:(?:and|,|\\.|then) )+(?:then )?(?:tell|say) (?:it |this |that |them )?(?:to )?({person} (?:at|in|by) {place})"
    to: "tell the \\1 of \\2 to \\3"
  - {name: who_is_there, style: question, cost: 0.02, match: "\\bwho is (in|at) ({place}) ?[?.,] (?:please )?tell me (?:their|his|her) ({info})", to: "tell me the \\3 of the person \\1 the \\2"}
  - {name: count_them, style: casual_verb, match: "\\bcount (?:the |all the |all )?(?=(?:{person}|{thing}))", to: "tell me how many "}
  - {name: tell_me_after, style: noise, match: "([?.]) (?:please )?tell me(?: ,)?(?: please)? ?[.!]?$", to: "\\1"}
  - {name: tell_me_colon, style: noise, match: "\\btell me [:,] ", to: "tell me "}
  - {name: dispose_by_throwing, style: casual_verb, match: "\\b(?:dispose of|get rid of|discard|throw away|throw) (it|them) by throw (?:it|them)\\b", to: "throw \\1"}
  - {name: bring_him_thing, style: reorder, cost: 0.01, match: "({v:deliver}) (him|her|them) ((?:the |a |an |some )?{thing})((?: (?:from|on|off|at|in) {place})?)", to: "take \\3\\4 and \\1 it to \\2"}
  - {name: hand_person_thing, style: reorder, cost: 0.01, match: "({v:deliver}) ({person})((?: (?:at|in|by) {place})?) ((?:some )?{thing})((?: (?:from|on|off|at|in) {place})?)", to: "take \\4\\5 and \\1 it to \\2\\3"}
  - name: needs_found_elsewhere
    style: split
    cost: 0.04
    match: "({person})((?: (?:in|at|by) {place})?) (?:needs|wants|would like) ((?:some )?{thing})(?: ;| ,| \\.)+ (?:please )?(?:find|locate|get|grab|take) (?:one|it) ((?:in|at|from|on) {place})(?: ,| and)+ (?:(?:take|grab|pick up|get) it(?: up)?(?: ,| and)+ )?(?:{v:deliver}) it to (?:her|him|them)"
    to: "find \\3 \\4 , take it and deliver it to \\1\\2"
  - name: needs_then_take_it
    style: split
    cost: 0.04
    match: "({person})((?: (?:in|at|by) {place})?) (?:needs|wants|would like) ((?:some )?{thing}) ((?:from|on|in|at) {place})(?: ;| ,| \\.)+ (?:please )?(?:take|pick up|grab|get|fetch) it(?: up)?(?: ,| and)+ (?:{v:deliver}) it to (?:her|him|them)"
    to: "take \\3 \\4 and give it to \\1\\2"
  - {name: person_needs_thing, style: reorder, cost: 0.02, match: "(?:^|(?<=[,.;!?] ))({person})((?: (?:in|at|by) {place})?) (?:needs|wants|would like|is waiting for|asked for|asks for|has asked for|is asking for|gets|should get|is getting|receives|will get|should receive) ((?:some )?{thing})((?: (?:from|on|off|at|in) {place})?)(?:(?: ,| \\.| and| so)+ (?:please )?(?:{v:deliver}) (?:it|them) to (?:him|her|them))?", to: "take \\3\\4 and give it to \\1\\2"}
  - {name: deliver_to_placement, style: casual_verb, match: "\\b(?:deliver|bring|carry) ((?:the |a |an |some )?{thing}) (?:to|on|onto|at) ({placement})", to: "put \\1 on the \\2"}
  - {name: where_then, style: reorder, cost: 0.01, match: "({place})(?: ,)? where (?:you (?:are to|should|can|will|must|need to|have to|are going to) )?(?=(?:{verb}))", to: "\\1 and "}
  - {name: meet_synonyms, style: casual_verb, match: "\\b(?:get to know|make the acquaintance of)\\b", to: "meet"}
  - {name: count_verb, style: casual_verb, match: "\\b(?:count|determine|figure out|find out|work out|check|say|report|give me|let me know|tell me)(?: to me)? (?:the number of|how many)\\b", to: "tell me how many"}

  # -- questions in place of commands ------------------------------------------------------------
  - name: how_many_things
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:how many|the number of) (?:of the )?({thing}) {gap}(?:on|in|at|inside|upon) ({placement})(?: (?:are there|there are|are|is there|there is|can you see|do you see|are placed))?"
    to: "tell me how many \\1 there are on the \\2"
  - name: how_many_people_wearing
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:how many|the number of) ({person}) (?:are |who are |that are )?(in|at) ({room}) (?:are |who are |that are |who |that )?(?:have get|have got|has got|have|has|with|wear|wearing|dressed in|in) (?:on )?({look}) ({look})(?: on)?"
    to: "tell me how many \\1 \\2 the \\3 are wearing \\4 \\5"
  - name: how_many_people
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:how many|the number of) ({person}) (?:are there |there are |(?:who|that) (?:are|is) )?(?:are |is )?({look} )?{gap}(?:in|at|inside) ({room})(?: (?:are there|there are|are|is))?"
    to: "tell me how many \\1 \\2are in the \\3"
  - name: how_many_people_look_after
    style: question
    cost: 0.02
    match: "tell me how many ({person}) are in ({room}) (?:(?:who|that) )?(?:are |is )?({look})"
    to: "tell me how many \\1 \\3 are in the \\2"
  - name: find_extreme
    style: question
    cost: 0.02
    match: "\\b(?:find|identify|determine|figure out|find out|check|see|look for|locate|tell me) (?:which|what)?(?: is)? ?({comparison}) ((?:object|item|thing|one) |{category} )?(?:on|at) ({placement})(?: and tell me(?: (?:what|which)(?: one)? (?:it|that) is)?)?"
    to: "tell me what is the \\1 \\2on the \\3"
  - name: look_at_then_extreme
    style: question
    cost: 0.02
    match: "\\b(?:look at|check|inspect|examine|see) (?:the )?(?:objects|items|things)(?: that are| which are)? (?:on|at) ({placement})(?: and| ,)+ tell me (?:which|what)(?: one| object| item)? is ({comparison})"
    to: "tell me what is the \\2 object on the \\1"
  - name: extreme_then_place
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:which|what) (?:object |one |item |thing )?(?:is |'s )?({comparison})(?: one| object| item| thing)? (?:on|at) ({placement})"
    to: "tell me what is the \\1 object on the \\2"
  - name: extreme_topic_first
    style: question
    cost: 0.02
    match: "(?:^|(?<=[.;!?] ))({comparison}) ((?:object|one|item|thing) |{category} )?(?:on|at) ({placement})(?: [.?:,])?(?: (?:what|which) (?:is it|one is it|one))?(?= ?[?.!]? ?$| ?[?.!] )"
    to: "tell me what is the \\1 \\2on the \\3"
  - name: look_at_extreme_there
    style: question
    cost: 0.02
    match: "\\b(?:look at|check|inspect|examine|go to) ({placement})(?: and| ,| \\.)+ (?:tell me )?(?:what|which) is ({comparison}) ((?:object|one|item|thing) |{category} )?there"
    to: "tell me what is the \\2 \\3on the \\1"
  - name: fronted_extreme
    style: question
    cost: 0.02
    match: "(?:^|(?<=[.;!?] ))(?:on|at) ({placement})(?: ,)? (?:tell me )?(?:which|what) (?:object |one |item |thing )?(?:is |'s )?({comparison})( (?:object|one|item|thing)| {category})?"
    to: "tell me what is the \\2 \\3 on the \\1"
  - name: extreme_object
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:which|what) (?:is |are )?(?:the )?(?:(?:one|object|item|thing|product)s? |of the (?:objects|items|things) )?(?:{gap})?(?:on|at|in|upon) ({placement}) (?:is |would be |seems )?({comparison})(?: (?:one|object|item|thing))?"
    to: "tell me what is the \\2 object on the \\1"
  - name: extreme_of_category
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:which|what) (?:is |are )?({category}) (?:{gap})?(?:on|at|in|upon) ({placement}) (?:is |would be |seems )?({comparison})(?: (?:one|object|item|thing))?"
    to: "tell me what is the \\3 \\1 on the \\2"
  - name: extreme_named_first
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:which|what) (?:is |are )?({comparison}) ((?:object|item|thing|one|product) |{category} )?(?:{gap})?(?:on|at|in|upon) ({placement})"
    to: "tell me what is the \\1 \\2on the \\3"
  - name: extreme_object_word
    style: question
    match: "\\b({comparison}) (?:one|item|thing|product)\\b"
    to: "the \\1 object"
  - name: ask_person_for_info
    style: reorder
    cost: 0.02
    match: "\\b(?:ask|get|find out|learn|check|figure out) ({person} (?:at|in|by) {place}) (?:for|about) (?:their|his|her) ({info})(?: \\.| and| ,)+ (?:then )?(?:tell|give|pass|share|say)(?: it| this| that)?(?: on)?(?: to)? ({person} (?:at|in|by) {place})(?: what it is| it)?"
    to: "tell the \\2 of \\1 to \\3"
  - name: person_topic_info
    style: question
    cost: 0.02
    match: "(?:^|(?<=[.;!?] ))({person} (?:at|in|by) {place})(?: \\.| ,| :| \\?)* (?:tell me )?(?:what|which) is (?:their|his|her) ({info})"
    to: "tell me the \\2 of \\1"
  - name: room_topic_count
    style: question
    cost: 0.02
    match: "(?:^|(?<=[.;!?] ))({room}) (?::|,|\\.|-) (?:tell me )?how many ({person})"
    to: "tell me how many \\2 are in the \\1"
  - name: person_info_question
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:what|which) is ({info}) of ({person}) (?:{gap})?(in|at|by|near) ({place})"
    to: "tell me the \\1 of the \\2 \\3 the \\4"
  - name: person_info_question_2
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:what|which|in which|in what) ({info}) (?:is|does|has) ({person}) (in|at|by|near) ({place})(?: (?:in|have|has|show|showing|make|making|doing|taking))?"
    to: "tell me the \\1 of the \\2 \\3 the \\4"
  - name: who_is
    style: question
    cost: 0.02
    match: "(?:tell me )?who is ({person}) (in|at|by|near) ({place})"
    to: "tell me the name of the \\1 \\2 the \\3"
  - name: person_info_name
    style: question
    cost: 0.02
    match: "(?:tell me )?(?:what|how) is ({person}) (in|at|by|near) ({place}) (?:called|named)"
    to: "tell me the name of the \\1 \\2 the \\3"

  # -- relative clauses and participles ---------------------------------------------------------
  - {name: take_thing_relative, style: relative, cost: 0.01, match: "({v:take}) ((?:some )?{thing})(?: ,)? (?:that|which) (?:is|are) (?:currently |now |located |placed |lying |sitting |kept |stored |resting |standing |found |waiting )?(?:on top of|on|in|at|inside)\\b", to: "\\1 \\2 from"}
  - {name: thing_has_been, style: relative, cost: 0.01, match: "({thing})(?: ,)? (?:that|which) (?:has|have)(?: been)? (?:(?!Q\\d)\\w+ ){0,2}?(on|in|at|inside)\\b", to: "\\1 \\2"}
  - name: thing_relative
    style: relative
    cost: 0.01
    match: "({thing})(?: ,)? (?:that|which) (?:is|are|you will find|you can find|you will see|you can see|should be|must be) (?:currently |now |located |placed |lying |sitting |kept |stored |resting |standing |found |waiting )?(on top of|on|in|at|inside|by|near)\\b"
    to: "\\1 \\2"
  - {name: you_will_find, style: relative, cost: 0.01, match: "({thing}) (?:you will find|you can find|you will see|you can see) (on|in|at|inside)\\b", to: "\\1 \\2"}
  - {name: thing_participle, style: relative, cost: 0.01, match: "({thing}) (?:currently )?(?:located|placed|lying|sitting|kept|stored|resting|standing|found|waiting|sitting there|left) (on|in|at|inside|by|near)\\b", to: "\\1 \\2"}
  - name: person_relative
    style: relative
    cost: 0.01
    match: "({person})(?: ,)? (?:who|that) (?:is|are|can be found|can be find|is to be find|will be find|can be|should be|will be|you will find) (?:also |currently |now |waiting |standing |located |staying |hanging out |found |right )?(in|at|on|by|near|next to|inside|beside)( {place})(?: ,(?= and| then|$| to| {v:deliver}| {v:speak}))?"
    to: "\\1 \\2\\3"
  - {name: described_relative_again, style: described, match: "({person}) (?:who|that) (?:is|are) ({look})", to: "\\1 \\2"}
  - {name: person_place_posed, style: described, match: "({person}) ((?:in|at|by) {place}) (?:who|that) (?:is|are) ({pose})", to: "\\1 who is \\3 \\2"}
  - {name: person_place_worn, style: described, match: "({person}) ((?:in|at|by) {place}) (?:who|that) (?:is|are) ({worn})", to: "\\1 \\3 \\2"}
  - {name: guide_at_to, style: relative, cost: 0.01, match: "({v:guide}) ({person}) (?:at|in) ({place})(?: ,)? (to|into)\\b", to: "\\1 \\2 from \\3 \\4"}
  - {name: person_comma_is_at, style: split, cost: 0.02, match: "({person}) (?:,|;|\\.) (?:she|he|they|them) (?:is|are) (?:also |currently |now |waiting |standing |located |staying )?(in|at|by|near|inside) ({place})(?: too| as well)?", to: "\\1 \\2 the \\3"}
  - {name: there_is_at_place, style: split, match: "(?:^|(?<=[,.;!?] ))(in|at|by|near|inside|on) ({place})(?: ,)? there (?:is|are) ((?:a |an |the |some )?(?:{person}|{thing}))", to: "there is \\3 \\1 the \\2"}
  - {name: take_on_from, style: relative, match: "({v:take}) ((?:some )?{thing}) (?:on|in|at) ({place})(?! (?:to|onto|into)\\b)", to: "\\1 \\2 from \\3"}
  - {name: person_participle, style: relative, cost: 0.01, match: "({person}) (?:currently )?(?:waiting|located|staying|hanging out|found) (in|at|by|near|next to|beside)\\b", to: "\\1 \\2"}
  - {name: on_top_of, style: noise, match: "\\bon top of\\b", to: "on"}
  - {name: next_to, style: noise, match: "\\b(?:next to|beside|close to|over by)\\b", to: "by"}

  # -- split sentences: a statement of where something is ----------------------------------------
  - name: thing_is_at_before
    style: split
    cost: 0.04
    match: "(?:^|(?<=[,.;!?] ))(?:there is |there are |there should be |there might be |there will be |there may be |you should find |you will find |you can find |you might find )?(?:a |an |the |some )?({thing}) (?:is |are |should be |might be )?(?:currently |located |placed |lying |sitting |waiting |resting |kept )?(on|in|at|inside) ({place}) (?:[.,;!]|and) ({gap})\\b(?:it|them)\\b"
    to: "\\4the \\1 from the \\3"
  - name: thing_is_at_after
    style: split
    cost: 0.04
    match: "({thing})({gap}) (?:[.;,?]|and) (?:it|they) (?:is|are) (?:currently |located |placed |lying |sitting |resting |kept )?(on|in|at|inside) ({place})"
    to: "\\1 from the \\4\\2"
  - name: person_is_at_then_follow
    style: split
    cost: 0.04
    match: "(?:^|(?<=[,.;!?] ))({person}) (?:is|are|will be|should be|is waiting|waits|is standing|is sitting) (?:currently |now |waiting |standing |located |staying )?(in|at|by|near|inside) ({place}) ?[.,;!] (?:then )?follow (?:her|him|them) (?:from there )?(to|into) ({place})"
    to: "follow \\1 from the \\3 to the \\5"
  - name: person_is_at_then_deliver
    style: split
    cost: 0.04
    match: "(?:^|(?<=[,.;!?] )|(?<=\\band ))({person}) (?:is|are|will be|should be|is waiting|waits|is standing|is sitting) (?:currently |now |waiting |standing |located |staying )?(in|at|by|near|inside) ({place}) ?[.,;!] (.*?\\b(?:{v:deliver}) (?:it|them) to) (?:him|her|them)\\b"
    to: "\\4 \\1 \\2 the \\3"
  - name: person_is_at_then_meet
    style: split
    cost: 0.04
    match: "(?:^|(?<=[,.;!?] ))({person}) (?:is|are|will be|should be|is waiting|waits|is standing|is sitting) (?:currently |now |waiting |standing |located |staying )?(in|at|by|near|inside) ({place}) ?[.,;!] (?:then )?(?:go there(?: ,| and)? )?(meet|greet|find|locate|say hello to|introduce yourself to) (?:him|her|them)\\b"
    to: "\\4 \\1 \\2 the \\3"
  - name: someone_is_there
    style: split
    cost: 0.04
    match: "(?:^|(?<=[,.;!?] ))(?:there (?:is|are|should be|might be) ({person})( {look})?( {look}| calling)? (in|at|by|near|inside) ({place})( {look})?|({person})( {look})? (?:is|are)( {look}| calling)? (in|at|by|near|inside) ({place})|({person}) (in|at|by|near|inside) ({place}) (?:is|are) ({look}|calling)) ?(?:[.,;!]|and)"
    to: "find \\1 \\2 \\3 \\6 \\7 \\8 \\9 \\12 \\15 \\4\\10\\13 the \\5\\11\\14 ."
  - name: topic_person_first
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))({person})(?: ,)? ((?:in|at|by|near) {place})(?: \\?| :| \\.| ,)+ (?:please )?(?=(?:{verb})\\b)"
    to: "find \\1 \\2 and "
  - name: topic_person_place
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))(?:({person}) , ({place})|({place}) , ({person}))(?: \\?| :| \\.| ,)+ (?:please )?(?=(?:{verb})\\b)"
    to: "find \\1 \\4 in \\2 \\3 and "
  - name: topic_clothes_count
    style: question
    cost: 0.03
    match: "(?:^|(?<=[.;!?] ))({look}) ({look}) (in|at) ({room})(?: \\.| ,| :| -)+ (?:tell me )?how many ({person}) (?:are )?(?:wearing|in|dressed in|have on|with) (?:them|those|these|one|it)"
    to: "tell me how many \\5 in the \\4 are wearing \\1 \\2"
  - name: topic_thing_count
    style: question
    cost: 0.03
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) (?:on|in|at) ({placement})(?: \\.| ,| :| -)+ (?:tell me )?how many(?: are there| of them| are on it| are there on it)?(?= ?[?.!]? ?$)"
    to: "tell me how many \\1 there are on the \\2"
  - name: topic_thing_to_place
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) (from {place}) (?:onto|on|to|into|in) ({placement})(?= ?[,.!?]|$)"
    to: "take \\1 \\2 and put it on \\3"
  - name: topic_thing_to_person
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) (from {place}) to ({person}(?: (?:in|at|by) {place})?)(?= ?[,.!?]|$)"
    to: "take \\1 \\2 and bring it to \\3"
  - name: topic_thing_to_me
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) (from {place})(?: ,)? (?:to me|for me|here)(?= ?[,.!?]|$)"
    to: "bring me \\1 \\2"
  - name: topic_people_count
    style: question
    cost: 0.03
    match: "(?:^|(?<=[.;!?] ))({person}) ((?:in|at) {room}) ({look})(?: \\.| ,| :| -| \\?)+ (?:tell me )?how many"
    to: "tell me how many \\1 \\2 are \\3"
  - name: topic_thing_first
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) ((?:from|on|in|at) {place})(?: \\?| :| \\.| ,)+ (?:please )?(?:then )?(?=(?:{verb})\\b)"
    to: "take \\1 \\2 and "
  - name: topic_place_first
    style: split
    cost: 0.02
    match: "(?:^|(?<=[.;!?] ))({place})(?: :| \\.| ,)+ (?=(?:{verb}|how many)\\b)"
    to: "in the \\1 , "
  - {name: there_find_them, style: split, cost: 0.01, match: "\\bthere (?:is|are) ({person}) there ?[.,;!] (?:then )?(?:find|locate|approach) (?:them|her|him)\\b", to: "find \\1"}
  - {name: find_then_find_them, style: split, match: "(\\b(?:find|locate) [^.;!?]*?)(?: [.;,]| and)+ (?:then )?(?:find|locate|approach|go to) (?:them|her|him)(?: (?:and|,))?", to: "\\1 and"}
  - name: has_a_question_meet
    style: split
    cost: 0.03
    match: "(?:^|(?<=[,.;!?] ))({person})((?: (?:in|at|by) {place})?)(?: there)?(?: ,)? (?:has|have|has got|wants to ask you|would like to ask you|is asking) ({question})(?: for you)?(?: ,| \\.| ;| so| and)+ (?:please )?(meet|greet) (?:him|her|them) and answer (?:it|them|that|this)\\b"
    to: "\\4 \\1\\2 and answer \\3"
  - {name: there_should_be, style: split, cost: 0.03, match: "\\bthere (?:is|are|should be|might be|will be) ({person})(?: there)? ?[.;,!] ", to: "find \\1 . "}
  - {name: find_then_follow_from_there, style: split, cost: 0.03, match: "\\bfind ({person}) ((?:at|in|by) {place})(?: \\.| ,| and| ;| then)+ follow (?:him|her|them) (?:from there )(to|into) ({place})", to: "follow \\1 from \\2 to \\4"}
  - {name: go_find_follow_from_there, style: split, cost: 0.03, match: "\\bgo to ({place})(?: ,| and| then| \\.)+ find ({person})(?: ,| and| then| \\.| ;)+ follow (?:him|her|them) from there (to|into) ({place})", to: "follow \\2 from \\1 to \\4"}
  - {name: find_then_info, style: question, cost: 0.02, match: "\\bfind ({person} (?:at|in|by) {place})(?: \\.| ,| and| ;)+ (?:tell me )?(?:(?:what|which) is |tell me )(?:their|his|her) ({info})", to: "tell me the \\2 of \\1"}
  - name: needs_then_fetch
    style: split
    cost: 0.04
    match: "({person})((?: (?:in|at|by) {place})?)(?: ,)? (?:needs|wants|should receive|should get|would like|is to receive|must receive|is waiting for) ((?:some )?{thing})(?: ;| ,| \\.| and)+ (?:please )?(?:{v:take}) (?:it|them) ((?:from|off|on|at) {place}) and (?:{v:deliver}) (?:it|them) to (?:him|her|them)"
    to: "take \\3 \\4 and give it to \\1\\2"
  - {name: find_follow_from_same, style: split, cost: 0.03, match: "\\bfind ({named}) (?:at|in) ({place})(?: \\.| ;| ,| and)+ (?:then )?follow (?:him|her|them) from \\2 (to|into) ({place})", to: "follow \\1 from \\2 to \\4"}
  - name: passive_take_to
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) ((?:on|in|at|from) {place}) (?:should|must|needs to|has to|is to|is going to) be (?:grasp|take|get|grab|pick up|fetch|collect|find|taken|grasped|picked up|fetched) (?:and )?(?:then )?(?:take|bring|carry|deliver|taken|brought|carried|delivered) to ({place}|{person}(?: (?:in|at) {place})?)"
    to: "take \\1 \\2 and bring it to \\3"
  - {name: find_follow_to, style: split, cost: 0.03, match: "\\b(?:find|go to|locate|look for) ({named}) (at|in|by) ({place})(?: ,| and| then| \\.| ;)+ follow (?:him|her|them)(?: from there)? (to|into) ({place})", to: "follow \\1 from \\3 to \\5"}
  - name: tell_info_to_other
    style: reorder
    cost: 0.02
    match: "\\b(?:look at|observe|check|watch|find|see|go to) ({person} (?:at|in|by) {place})(?: and| ,)? (?:note|see|check|get|find out|learn|remember|figure out|look at) (?:what )?({info})(?: they are making| they make| they are in| they have)?(?: \\.| ,| and| then)+ (?:then )?(?:tell|say|give|pass|share|report)(?: it| this| that)?(?: on)?(?: to)? ({person} (?:at|in|by) {place})"
    to: "tell the \\2 of \\1 to \\3"
  - {name: asked_then_tell, style: reorder, cost: 0.02, match: "\\btell me ({info}) of ({person} (?:at|in|by) {place}) ?[?.;,] (?:then )?(?:tell|say it to|tell it to|report it to|pass it on to|pass it to) ({person} (?:at|in|by) {place})", to: "tell the \\1 of \\2 to \\3"}
  - {name: topic_thing_it, style: split, cost: 0.03, match: "(?:^|(?<=[.;!?] ))((?:some )?{thing})(?: :| ,| \\.| -)+ (.*?)\\bit\\b", to: "\\2\\1"}
  - name: put_there_get_it_from
    style: split
    cost: 0.03
    match: "({v:place}|{v:deliver}) ((?:some )?{thing}) ((?:on|to|onto|in|into) {place})(?: \\.| ,| ;)+ (?:you will |then )?(?:get|take|grab|find|pick up|fetch) it (?:from|off|in|at|on) ({place})(?: first)?"
    to: "take \\2 from \\4 and \\1 it \\3"
  - {name: which_goes_to, style: split, cost: 0.03, match: "({thing}) ((?:from|off) {place})(?: ,)? (?:which|that) (?:goes|is going|should go|needs to go|has to go|is for|is meant for) to ({person}(?: (?:on|in|at|by) {place})?)", to: "\\1 \\2 and bring it to \\3"}
  - {name: follow_starting_from, style: reorder, cost: 0.02, match: "\\bfollow ({named})(?: ,)? (?:starting|beginning|start) (?:from|at) ({place}) and (?:go|going|end|ending|ending up|continue|continuing) (?:all the way )?(?:to|at|in) ({place})", to: "follow \\1 from \\2 to \\3"}
  - {name: look_there_first, style: noise, match: "(?: \\.| ,| ;)? (?:find|look for|search for|locate) (?:one|it) there first(?= ?[.!?]?$)", to: ""}
  - name: thing_needs_finding
    style: split
    cost: 0.03
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) (?:needs to be|must be|has to be|should be|is to be) (?:find|found|located|fetched|picked up|grabbed|taken|brought|locate|fetch|take|grab)(?: :| \\.| ,| ;)+ (.*?)\\bit\\b"
    to: "\\2\\1"
  - name: has_a_question
    style: split
    cost: 0.03
    match: "(?:^|(?<=[,.;!?] ))({person})((?: (?:in|at|by) {place})?)(?: there)?(?: ,)? (?:has|have|has got|wants to ask you|would like to ask you|is asking) ({question})(?: for you)?(?: ,| \\.| ;| so| and)+ (?:please )?(?:(?:meet|greet|find|approach) (?:him|her|them) and )?answer (?:it|them|that|this)\\b"
    to: "find \\1\\2 and answer \\3"
  - {name: there_should_be, style: split, cost: 0.03, match: "\\bthere (?:is|are|should be|might be|will be) ({person})(?: there)? ?[.;,!] ", to: "find \\1 . "}
  - {name: find_then_follow_from_there, style: split, cost: 0.03, match: "\\bfind ({person}) ((?:at|in|by) {place})(?: \\.| ,| and| ;| then)+ follow (?:him|her|them) (?:from there )(to|into) ({place})", to: "follow \\1 from \\2 to \\4"}
  - {name: go_find_follow_from_there, style: split, cost: 0.03, match: "\\bgo to ({place})(?: ,| and| then| \\.)+ find ({person})(?: ,| and| then| \\.| ;)+ follow (?:him|her|them) from there (to|into) ({place})", to: "follow \\2 from \\1 to \\4"}
  - {name: find_then_info, style: question, cost: 0.02, match: "\\bfind ({person} (?:at|in|by) {place})(?: \\.| ,| and| ;)+ (?:tell me )?(?:(?:what|which) is |tell me )(?:their|his|her) ({info})", to: "tell me the \\2 of \\1"}
  - name: needs_then_fetch
    style: split
    cost: 0.04
    match: "({person})((?: (?:in|at|by) {place})?)(?: ,)? (?:needs|wants|should receive|should get|would like|is to receive|must receive|is waiting for) ((?:some )?{thing})(?: ;| ,| \\.| and)+ (?:please )?(?:{v:take}) (?:it|them) ((?:from|off|on|at) {place}) and (?:{v:deliver}) (?:it|them) to (?:him|her|them)"
    to: "take \\3 \\4 and give it to \\1\\2"
  - {name: find_follow_from_same, style: split, cost: 0.03, match: "\\bfind ({named}) (?:at|in) ({place})(?: \\.| ;| ,| and)+ (?:then )?follow (?:him|her|them) from \\2 (to|into) ({place})", to: "follow \\1 from \\2 to \\4"}
  - name: passive_take_to
    style: split
    cost: 0.04
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) ((?:on|in|at|from) {place}) (?:should|must|needs to|has to|is to|is going to) be (?:grasp|take|get|grab|pick up|fetch|collect|find|taken|grasped|picked up|fetched) (?:and )?(?:then )?(?:take|bring|carry|deliver|taken|brought|carried|delivered) to ({place}|{person}(?: (?:in|at) {place})?)"
    to: "take \\1 \\2 and bring it to \\3"
  - {name: find_follow_to, style: split, cost: 0.03, match: "\\b(?:find|go to|locate|look for) ({named}) (at|in|by) ({place})(?: ,| and| then| \\.| ;)+ follow (?:him|her|them)(?: from there)? (to|into) ({place})", to: "follow \\1 from \\3 to \\5"}
  - name: tell_info_to_other
    style: reorder
    cost: 0.02
    match: "\\b(?:look at|observe|check|watch|find|see|go to) ({person} (?:at|in|by) {place})(?: and| ,)? (?:note|see|check|get|find out|learn|remember|figure out|look at) (?:what )?({info})(?: they are making| they make| they are in| they have)?(?: \\.| ,| and| then)+ (?:then )?(?:tell|say|give|pass|share|report)(?: it| this| that)?(?: on)?(?: to)? ({person} (?:at|in|by) {place})"
    to: "tell the \\2 of \\1 to \\3"
  - {name: asked_then_tell, style: reorder, cost: 0.02, match: "\\btell me ({info}) of ({person} (?:at|in|by) {place}) ?[?.;,] (?:then )?(?:tell|say it to|tell it to|report it to|pass it on to|pass it to) ({person} (?:at|in|by) {place})", to: "tell the \\1 of \\2 to \\3"}
  - {name: topic_thing_it, style: split, cost: 0.03, match: "(?:^|(?<=[.;!?] ))((?:some )?{thing})(?: :| ,| \\.| -)+ (.*?)\\bit\\b", to: "\\2\\1"}
  - name: put_there_get_it_from
    style: split
    cost: 0.03
    match: "({v:place}|{v:deliver}) ((?:some )?{thing}) ((?:on|to|onto|in|into) {place})(?: \\.| ,| ;)+ (?:you will |then )?(?:get|take|grab|find|pick up|fetch) it (?:from|off|in|at|on) ({place})(?: first)?"
    to: "take \\2 from \\4 and \\1 it \\3"
  - {name: which_goes_to, style: split, cost: 0.03, match: "({thing}) ((?:from|off) {place})(?: ,)? (?:which|that) (?:goes|is going|should go|needs to go|has to go|is for|is meant for) to ({person}(?: (?:on|in|at|by) {place})?)", to: "\\1 \\2 and bring it to \\3"}
  - {name: follow_starting_from, style: reorder, cost: 0.02, match: "\\bfollow ({named})(?: ,)? (?:starting|beginning|start) (?:from|at) ({place}) and (?:go|going|end|ending|ending up|continue|continuing) (?:all the way )?(?:to|at|in) ({place})", to: "follow \\1 from \\2 to \\3"}
  - {name: look_there_first, style: noise, match: "(?: \\.| ,| ;)? (?:find|look for|search for|locate) (?:one|it) there first(?= ?[.!?]?$)", to: ""}
  - name: thing_needs_finding
    style: split
    cost: 0.03
    match: "(?:^|(?<=[.;!?] ))((?:some )?{thing}) (?:needs to be|must be|has to be|should be|is to be) (?:find|found|located|fetched|picked up|grabbed|taken|brought|locate|fetch|take|grab)(?: :| \\.| ,| ;)+ (.*?)\\bit\\b"
    to: "\\2\\1"
  - {name: ingrid_heading, style: split, cost: 0.04, match: "({person}) ((?:at|in) {place})(?: ,)? (?:is|are) (?:go to|heading to|going to|walking to|moving to|on the way to|on her way to|on his way to|on their way to|headed to) ({place})(?: \\.| ;| ,)+ (?:please )?follow (?:her|him|them)(?: there)?", to: "follow \\1 from \\2 to the \\3"}
  - {name: starting_from, style: reorder, cost: 0.02, match: "(?:^|(?<=[.;!?] ))(?:starting|beginning|start|begin) (?:from|at) ({place})(?: ,)? follow ({person})", to: "follow \\2 from the \\1"}
  - name: person_is_at_before
    style: split
    cost: 0.04
    match: "(?:^|(?<=[,.;!?] ))({person}) (?:is|are|will be|should be|is waiting|waits|is standing|is sitting) (?:currently |now |waiting |standing |located |staying )?(in|at|by|near|inside) ({place}) ?[.,;!]"
    to: "find \\1 \\2 the \\3 ."
  - name: person_is_at_after_find
    style: split
    cost: 0.04
    match: "\\b((?:find|locate|meet|greet)(?: the| a)?) ({person})({gap}) ?[.;,] (?:she|he|they) (?:is|are) (?:currently |now |waiting |standing |located |staying )?(in|at|by|near|inside) ({place})"
    to: "\\1 \\2 \\4 the \\5\\3"
  - name: person_is_at_after
    style: split
    cost: 0.04
    match: "\\b({verb})({gap})({person})((?:(?!Q\\d+[A-Z]*P)[^.;!?])*?) ?[.;,] (?:she|he|they) (?:is|are) (?:currently |now |waiting |standing |located |staying )?(in|at|by|near|inside) ({place})"
    to: "find \\3 \\5 the \\6 and \\1\\2them\\4"

  # -- reordered clauses --------------------------------------------------------------------------
  - {name: once_there, style: reorder, cost: 0.01, match: "\\b(?:once|when|after|as soon as) (?:you are |you get |you have arrived |you arrive )?there ,?|\\bwhile (?:you are )?there ,?|\\bonce arrived ,?", to: "then"}
  - {name: when_found, style: reorder, cost: 0.01, match: "(?:^|(?<=[.;!?] ))(?:once|when|after|as soon as) (?:you )?(?:have |'ve )?(?:find|see|spot|locate|reach|meet|found|got|get|have|hold|grab|take|pick up) (?:her|him|them|it)(?: ,)?", to: "then"}
  - {name: once_found, style: reorder, cost: 0.01, match: "(?:;|,|and)(?: ,)? (?:once|when|after|as soon as) (?:you )?(?:have )?(?:find|see|spot|locate|reach|meet|found|got|get|have|hold|grab|take|pick up) (?:her|him|them|it|one)(?: ,)?", to: " and"}
  - name: once_at_place
    style: reorder
    cost: 0.02
    match: "(?:^|(?<=[,.;!?] ))(?:once|when|after|as soon as|upon|on) (?:you (?:are|get|arrive|have arrived|reach|have reached|are at|go|have gone|enter|have entered|make it)|arriving|reaching|entering|getting|arrive|reach|enter|get) (?:in |at |to |into |inside )?({place})(?: ,)? (?:then )?"
    to: "go to the \\1 then "
  - {name: after_that, style: noise, match: "\\b(?:after that|afterwards|after this|once done|once you are done|when you are done|when done|once finished|when finished|having done so|following that|subsequently|later|next|finally|lastly|at last)\\b(?: ,)?", to: " then "}
  - {name: once_found_at_end, style: reorder, cost: 0.01, match: "(?: ,)? (?:once|when|after|as soon as) (?:you )?(?:have )?(?:find|found|locate|see|spot|meet|look for|search for|find) (?:her|him|them)(?= ?[.!?]?$)", to: ""}
  - {name: and_on_to, style: ellipsis, cost: 0.02, match: "(?: and| ,| then)+ (?:then )?on to ({place})", to: " and then go to \\1"}
  - {name: go_in_there, style: noise, match: "\\bgo (?:in |over |out )?there (?:and |, |then )+(?=(?:{verb}))", to: ""}
  - {name: then_go_there, style: reorder, cost: 0.02, match: "({place})((?:(?!Q\\d)[^.;!?])*?)\\bgo there\\b(?= ?[.!?]?$)", to: "\\1\\2go to \\1"}
  - {name: go_to_person, style: casual_verb, cost: 0.01, match: "\\bgo to ({person}) ((?:in|at|by) {place})", to: "find \\1 \\2"}
  - {name: same_person_again, style: pronoun, cost: 0.01, match: "\\b((?:find|meet|greet|locate) ({named})[^.;!?]*?)(?: \\.| ;| ,| and)+ (?:then )?(follow|guide|escort|lead|tell|answer|greet|meet) \\2\\b", to: "\\1 and \\3 them"}
  - {name: and_once_done, style: reorder, cost: 0.02, match: "(?: ,| ;)? and(?: ,)? (?:once|when|after|as soon as) (?:you )?(?:have )?([^,.;!?]+?) , ", to: " and \\1 , then "}
  - {name: before_doing_at_end, style: reorder, cost: 0.01, match: "(?: ,)? before (?:you )?(?=(?:{verb})\\b)", to: " , then "}
  - {name: done_first_at_end, style: reorder, cost: 0.04, match: "(^|[.;!?] )([^.;!?]+?) [.;,] ([^.;!?]+?) first(?= ?[.!?]?$)", to: "\\1\\3 , \\2"}
  - name: before_first
    style: reorder
    cost: 0.04
    match: "(^|[.;!?] )(?:before|prior to) (?:you )?([^,.;!?]+?) (?:,|then) ?([^.;!?]+)"
    to: "\\1\\3 , \\2"
  - name: but_first
    style: reorder
    cost: 0.04
    match: "(^|[.;!?] )([^.;!?]+?)(?: ,)? (?:but )?(?:before that|before you do that|before doing (?:that|so)|first)(?: ,)? (?!then\\b|, then\\b)([^.;!?]+)"
    to: "\\1\\3 , \\2"
  - name: once_you_have_it
    style: reorder
    cost: 0.02
    match: "(^|[.;!?] )(?:once|when|after|as soon as) you (?:have|are holding|hold) (?=(?:the |a |an |some )?{thing})"
    to: "\\1take "
  - name: once_done_first
    style: reorder
    cost: 0.02
    match: "(^|[.;!?] )(?:once|when|after|as soon as) (?:you )?(?:have )?([^,.;!?]+?) , (?:then )?([^.;!?]+)"
    to: "\\1\\2 , \\3"
  - name: after_done_last
    style: reorder
    cost: 0.04
    match: "(^|[.;!?] )([^.;!?]+?)(?: ,)? (?:after|once|as soon as) (?:you )?(?:have )?([^.;!?]+)"
    to: "\\1\\3 , \\2"

  - name: person_pronoun_before_name
    style: pronoun
    cost: 0.02
    match: "^((?:(?!Q\\d)[^.;!?])*?)\\b(?:her|him|them)\\b((?:(?!Q\\d+[A-Z]*P)[^.;!?])*?[,.;!?]? ?(?:(?!Q\\d+[A-Z]*P).)*?)({named})"
    to: "\\1\\3\\2them"
  - name: pronoun_before_its_name
    style: pronoun
    cost: 0.02
    match: "^((?:(?!Q\\d)[^.;!?])*?)\\b(?:it|them)\\b((?:(?!Q\\d+[A-Z]*[OC])[^.;!?])*?[,.;!?]? ?(?:(?!Q\\d+[A-Z]*[OC]).)*?)(?:the |a |an |some )?({thing})"
    to: "\\1the \\3\\2it"

  # -- structures said another way ---------------------------------------------------------------
  - {name: that_person, style: pronoun, cost: 0.01, match: "\\b(?:that|this|the same|said) (Q\\d+PH)\\b", to: "them"}
  - name: bring_from_to_me
    style: reorder
    cost: 0.01
    match: "({v:deliver}) ((?:the |a |an |some )?)({thing}) (?:from|on|off|at|in) ({place}) (?:back )?to me\\b"
    to: "\\1 me \\2\\3 from the \\4"
  - {name: bring_to_me, style: reorder, cost: 0.01, match: "({v:deliver}) ((?:the |a |an |some )?)({thing}) (?:back )?(?:to|for) me\\b", to: "\\1 me \\2\\3"}
  - {name: bring_me_it, style: reorder, match: "({v:deliver}) me (it|them)\\b", to: "\\1 it to me"}
  - {name: for_me, style: casual_verb, match: "\\b{v:take} ((?:(?!Q\\d)[^.;!?])*?{thing}(?:(?!Q\\d)[^.;!?])*?(?:(?:from|on|off|at|in) {place})?) for me\\b", to: "bring me \\1"}
  - {name: for_me_at_end, style: casual_verb, cost: 0.01, match: "\\bfor me(?= ?[.!?]?$)", to: ""}
  - name: deliver_from_to
    style: reorder
    cost: 0.02
    match: "({v:deliver}) ((?:the |a |an |some )?)({thing}) (?:from|off|on|at|in) ({place}) (to (?:the |a )?(?:{person}|{place}))"
    to: "take \\2\\3 from the \\4 and \\1 it \\5"
  - name: place_from_to
    style: reorder
    cost: 0.02
    match: "\\b(?:put|place) ((?:the |a |an |some )?)({thing}) (?:from|off) ({place}) (on|onto|in|into|at|to|inside) ({place})"
    to: "take \\1\\2 from the \\3 and put it on the \\5"
  - {name: put_to, style: casual_verb, match: "\\b(put|place) ((?:the |a |an |some )?{thing}|it) to (?={place})", to: "\\1 \\2 on "}
  - {name: follow_at_to, style: relative, cost: 0.01, match: "\\bfollow ({person}) (?:at|in|by) ({place}) (to|into) ", to: "follow \\1 from the \\2 to "}
  - name: said_again
    style: pronoun
    cost: 0.01
    match: "(Q\\d+[OC])\\b((?:(?!Q\\d+[A-Z]*P).)*?)\\b(bring|give|hand|deliver|carry|put|place|throw) (me )?(?:the |a |an |some |that |this |those |these |said |the same )?\\1\\b(?! (?:from|off|in|at) )"
    to: "\\1\\2\\3 \\4it"
  - {name: bring_me_it_again, style: pronoun, match: "({v:deliver}) me it\\b", to: "\\1 it to me"}
  - name: shared_source
    style: ellipsis
    cost: 0.03
    match: "\\b({v:take}) ((?:the |a |an |some )?{thing}) (?:and|,|and then|, and|as well as|plus) ((?:the |a |an |some )?{thing}) (from|on|off|in|at) ({place})"
    to: "\\1 \\2 \\4 the \\5 and \\1 \\3 \\4 the \\5"
  - name: follow_someone_at
    style: reorder
    cost: 0.03
    match: "\\b(?:follow) ((?:the |a |an )?)({someone}) (in|at|by|near|inside) ({place})"
    to: "find \\1\\2 \\3 the \\4 and follow them"
  - {name: say_to_someone_at, style: reorder, cost: 0.02, match: "\\b(?:say|tell) ({talk}) to ({someone}) ((?:in|at|by) {place})", to: "find \\2 \\3 and tell them \\1"}
  - {name: answer_someone_at, style: reorder, cost: 0.02, match: "\\banswer ({question}) (?:from|of|for) ({someone}) ((?:in|at|by) {place})", to: "find \\2 \\3 and answer \\1"}
  - name: ellipsis
    style: ellipsis
    cost: 0.03
    match: "\\b({verb})\\b((?:(?!{verb})[^.;!?])*?) (,|and|then|, then|and then|, and|, and then|as well as|plus) (?:also )?((?:the |a |an )?(?:{person}|{thing}) (?:in|at|on|from|near|by|inside) )"
    to: "\\1\\2 \\3 \\1 \\4"
  - {name: ellipsis_off, style: ellipsis, cost: 0.03, match: "\\b({v:take})\\b((?:(?!{verb})[^.;!?])*?) (,|and|then|, then|and then|, and) ((?:the |a |an )?{thing} (?:off|from) )", to: "\\1\\2 \\3 \\1 \\4"}
  - name: ellipsis_goto
    style: ellipsis
    cost: 0.03
    match: "\\b(go to|navigate to|move to|reach|enter) ({place})( (?:,|and|then|and then|, then|, and then|, and) )(?!go )(?:back )?(?:to |into )?({place})\\b"
    to: "\\1 \\2\\3\\1 \\4"
  - {name: find_again, style: ellipsis, cost: 0.03, match: "\\bfind ({person}) (at|in) ({place}) (,|and|then|and then|, and|, then) (?:again |also |too )?(at|in) ({place})", to: "find \\1 \\2 the \\3 \\4 find \\1 \\5 the \\6"}
  - {name: then_for, style: ellipsis, cost: 0.03, match: "\\b(find)\\b((?:(?!{verb})[^.;!?])*?) (and then|then|and|,|, then|, and then) for ", to: "\\1\\2 \\3 \\1 "}
  - {name: another_person, style: ellipsis, cost: 0.03, match: "\\b({v:find}) ((?:a |an |the )?)({person}) ((?:at|in) {place})( ,| and| then|, then| and then|, and then) (?:another|one more|a second|then one|one|someone else)(?: {person}| one)? ((?:at|in) {place})", to: "\\1 \\2\\3 \\4\\5 \\1 \\2\\3 \\6"}
  - {name: two_talks, style: ellipsis, cost: 0.02, match: "\\b({v:speak}) ((?:them |her |him |me )?)({talk}) (?:and|as well as|,|plus|and also) ({talk})", to: "\\1 \\2\\3 and \\1 \\2\\4"}
  - {name: find_then_greet, style: reorder, cost: 0.01, match: "\\b(?:find|locate) ({person}(?: (?:in|at|by) {place})?)(?: (?:\\.|,|and|then))+ {v:greet} (?:them|her|him)\\b", to: "greet \\1"}
  - {name: find_then_meet, style: reorder, cost: 0.01, match: "\\b(?:find|locate) ({person}(?: (?:in|at|by) {place})?)(?: (?:\\.|,|and|then))+ meet (?:them|her|him)\\b", to: "meet \\1"}
  - {name: ellipsis_next_sentence, style: ellipsis, cost: 0.03, match: "\\b({verb})\\b((?:(?!{verb})[^.;!?])*?) ([.;]) (then|and then|and|also|next) ((?:{person}|{thing}) (?:in|at|on|from|near|by|inside) )", to: "\\1\\2 \\3 \\4 \\1 \\5"}
  - {name: take_off_onto, style: reorder, cost: 0.02, match: "({v:take}) ((?:some )?{thing}) ((?:off|from) {place}) (?:and )?(?:onto|on to|over to|to) ({placement})", to: "take \\2 \\3 and put it on \\4"}
  - {name: ellipsis_talk, style: ellipsis, cost: 0.02, match: "\\b({v:speak}) ((?:me |them |her |him )?)({talk})((?: (?:,|and|then|and then|, and then|, then|, and))+) ({talk})", to: "\\1 \\2\\3\\4 \\1 \\2\\5"}
