# The grammar's own words: what the command grammars say, independent of any
# arena. The arena adds the nouns (rooms, placements, beacons, objects,
# categories, names, gestures, aliases); everything here is the language the
# commands are built from.
#
# verbs: each phrase with the verb classes it belongs to. The classes are the
# grammars' verb rules ($vbgoto, $vbtake, $vbdeliver, $vbplace, $vbfind,
# $vbspeak, $vbfollow, $vbguide of the 2015 and 2016 GPSR grammars) plus
# "answer". A phrase may belong to several classes ("take" is a take-verb, a
# deliver-verb and a guide-verb); the templates decide which reading fits.
# Multi-word phrases become one token joined by underscores (look for ->
# look_for), as in the thesis's keyword substitution.
verbs:
  go: [goto]
  go to: [goto]
  navigate: [goto]
  navigate to: [goto]
  reach: [goto]
  get into: [goto]
  enter: [goto]
  move to: [goto]
  take: [take, deliver, guide]
  grasp: [take]
  get: [take]
  pick up: [take]
  grab: [take]
  bring: [deliver]
  carry: [deliver]
  deliver: [deliver, place]
  give: [deliver]
  hand: [deliver]
  put: [place]
  place: [place]
  find: [find]
  look for: [find]
  locate: [find]
  search for: [find]
  tell: [speak]
  say: [speak]
  speak: [speak]
  answer: [answer]
  follow: [follow]
  guide: [guide]
  escort: [guide]
  lead: [guide]
  fetch: [take]
  meet: [meet]
  greet: [greet]
  salute: [greet]
  say hello to: [greet]
  introduce yourself to: [greet]
  tell me how many: [count]
  throw: [place]

# Things the robot can be asked to say or do in talk (noun type
# "information"), and the "question" it can be asked to answer (noun type
# "question"). canonical word: phrases that say it. A phrase starting with an
# article is also understood without it ("tell time", "answer question").
information:
  your_name: [your name]
  the_name_of_your_team: [the name of your team]
  the_time: [the time]
  what_time_is_it: [what time is it]
  the_date: [the date]
  what_day_is_today: [what day is today]
  what_day_is_tomorrow: [what day is tomorrow]
  the_day_of_the_month: [the day of the month]
  the_day_of_the_week: [the day of the week]
  something_about_yourself: [something about yourself]
  your_teams_name: [your team's name, your teams name]
  your_teams_country: [your team's country, your teams country]
  your_teams_affiliation: [your team's affiliation, your teams affiliation]
  a_joke: [a joke]
questions:
  a_question: [a question, the question]
  quiz: [a quiz, the quiz]

# People that are not named (noun type "person"). "man" and "man_call" are
# the thesis's words (Appendix D): a person, and a person calling the robot.
people:
  man: [a person, person, someone, somebody, the person, persons, people]
  man_call: [the calling person, a calling person, calling person, the person who is calling,
             person who is calling, the person calling, person calling, someone calling,
             someone who is calling, the one calling, the one who is calling,
             somebody calling, somebody who is calling, a person calling, a person who is calling,
             anyone calling, the person that is calling]

# How people are described and objects compared (the 2024-2026 command set): each
# canonical value with the phrases that say it, in the 2016 and the 2024 wordings ("rising
# left arm" and "raising their left arm" are one gesture). The values are the world model's
# (world_model/attributes.py); these are only the words. `describe` says how a described
# person is worded around the person word (`{person}`: person, persons, people; `{value}`: a
# phrase of the table), so "person raising their left arm" and "sitting person" are one
# keyword each: a person with that description.
gestures:
  waving: [waving]
  raising_left_arm: [raising their left arm, raising the left arm, raising left arm,
                     rising left arm, raising her left arm, raising his left arm]
  raising_right_arm: [raising their right arm, raising the right arm, raising right arm,
                      rising right arm, raising her right arm, raising his right arm]
  pointing_left: [pointing to the left, pointing left]
  pointing_right: [pointing to the right, pointing right]
postures:
  standing: [standing]
  sitting: [sitting]
  lying: [lying, lying down]
colours:
  blue: [blue]
  yellow: [yellow]
  black: [black]
  white: [white]
  red: [red]
  orange: [orange]
  gray: [gray, grey]
garments:
  t_shirt: [t shirt, t shirts, t-shirt, t-shirts, tshirt, tshirts]
  shirt: [shirt, shirts]
  blouse: [blouse, blouses]
  sweater: [sweater, sweaters]
  coat: [coat, coats]
  jacket: [jacket, jackets]
describe:
  person_words: [person, persons, people, someone, somebody, anyone, anybody]
  gesture: ["{value} {person}", "{person} {value}", "{person} who is {value}"]
  posture: ["{value} {person}", "{person} {value}", "{person} who is {value}"]
  clothes: ["{person} wearing {colour} {garment}", "{person} wearing a {colour} {garment}",
            "{person} wearing an {colour} {garment}", "{person} in {colour} {garment}",
            "{person} in a {colour} {garment}"]
  # clothes said without a person ("people in the kitchen are wearing red shirts")
  worn: ["wearing {colour} {garment}", "wearing a {colour} {garment}", "wearing an {colour} {garment}"]
# What the robot can be asked to tell about a person, and how objects are compared.
person_info:
  name: [name]
  pose: [pose, posture]
  gesture: [gesture]
comparisons:
  biggest: [biggest]
  largest: [largest]
  smallest: [smallest]
  heaviest: [heaviest]
  lightest: [lightest]
  thinnest: [thinnest]
# Places every arena has without a name of its own (noun type "exit"): `exit` is the way
# out of the home, through its entrance door ("guide him to the exit").
places:
  exit: [exit, the exit, way out, the way out]
# Words that stand for a place the command leaves unsaid (2016 Category III, noun type
# "unknown_room"): "guide him to the room" — which room, the robot must ask.
unsaid:
  room: [room]
# Phrases that name the arena's trash bin (its `trash_bin: true` location).
trash: [trash, trash bin, trash can, bin, garbage]

# Function words the syntax tags.
prepositions: [to, from, in, at, on, into, inside, of, onto, off, for, with, by, near]
pronouns:
  it: [it]
  her: [her]
  him: [him]
  them: [them]
  me: [me, us]
sequence: [and, then, also, after, afterwards]
# Words that carry nothing for the interpretation; dropped from the syntax.
fillers: [the, a, an, please, robot, which, who, is, are, there, you, could, can, would,
          will, kindly, now, just, next, finally, first, some, any, one, my, way, what,
          object, objects]

# Only for the optional trained-pipeline fallback (interpretation/fallback.py):
# verbs outside the grammar, by lemma, with the verb classes they stand for.
fallback_verbs:
  grab: [take]
  collect: [take]
  retrieve: [take]
  walk: [goto]
  drive: [goto]
  head: [goto]
  come: [goto]
  seek: [find]
  search: [find]
  spot: [find]
  drop: [place]
  leave: [place]
  set: [place]
  pass: [deliver]
  offer: [deliver]
  inform: [speak]
  ask: [answer]
  respond: [answer]
  reply: [answer]
  accompany: [follow]
  chase: [follow]
