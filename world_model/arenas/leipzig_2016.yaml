# The GPSR arena of RoboCup@Home 2016 in Leipzig ("Arena A"), as the thesis
# describes it (figure 5-3) and the 2016 command generator names it, laid out
# as a plausible apartment of 10 m x 8 m, extended with the words the thesis's
# own commands use (office, bathroom, desk, kitchen table, anna, alfred,
# pringles, sponge, soup, coke).
#
# Frame: x east, y north, metres; yaw in radians (0 east, 1.5708 north,
# 3.1416 west, -1.5708 south). Outlines are wall centre lines.
#
#   y=8 +----------------------+----------------------+
#       | cupboard sink bookcase sideshelf | tv stand bin|
#       | bar   dining    kitchen      ==  living  shelf|
#       |       table     table        door table       |
#       |            KITCHEN           |   LIVING ROOM  |
#  y=4.6+---door---------cabinet-------+-------door-----+
#       |  CORRIDOR                                    entrance -> outside
#  y=3  +-----door-------+---door---+---door-----------+
#       |  OFFICE  drawer| BATHROOM |  BEDROOM  bedside|
#       |      desk      |          |           bed    |
#   y=0 +----------------+----------+------------------+
#      x=0              3.5        5.5                 10
#
# The generator gives "dining room" as the room of the food category, but its
# own room list has no dining room: the dining table stands in the kitchen.
# Here the kitchen is an open kitchen with its dining area, and "dining room"
# is an alias of the kitchen.
name: leipzig_2016
description: >
  RoboCup@Home 2016 Leipzig GPSR arena (thesis figure 5-3, GPSRCmdGen 2016
  vocabulary) with the thesis's Appendix D words.

rooms:
  office:
    outline: [[0.0, 0.0], [3.5, 0.0], [3.5, 3.0], [0.0, 3.0]]
    stand_pose: [1.9, 1.6, 3.1416]
  bathroom:
    outline: [[3.5, 0.0], [5.5, 0.0], [5.5, 3.0], [3.5, 3.0]]
    stand_pose: [4.5, 1.6, -1.5708]
  bedroom:
    outline: [[5.5, 0.0], [10.0, 0.0], [10.0, 3.0], [5.5, 3.0]]
    stand_pose: [6.6, 1.8, 0.0]
  corridor:
    outline: [[0.0, 3.0], [10.0, 3.0], [10.0, 4.6], [0.0, 4.6]]
    stand_pose: [6.0, 3.8, 0.0]
  kitchen:
    outline: [[0.0, 4.6], [5.5, 4.6], [5.5, 8.0], [0.0, 8.0]]
    stand_pose: [1.4, 5.4, 1.5708]
  living_room:
    outline: [[5.5, 4.6], [10.0, 4.6], [10.0, 8.0], [5.5, 8.0]]
    stand_pose: [8.0, 6.0, 3.1416]

doors:
  entrance:      {between: [corridor, outside], center: [10.0, 3.8], width: 1.0, opens_at: 2.0, entrance: true}
  office_door:   {between: [corridor, office], center: [2.5, 3.0], width: 0.9}
  bathroom_door: {between: [corridor, bathroom], center: [4.5, 3.0], width: 0.9}
  bedroom_door:  {between: [corridor, bedroom], center: [6.5, 3.0], width: 0.9}
  kitchen_door:  {between: [corridor, kitchen], center: [1.4, 4.6], width: 0.9}
  living_door:   {between: [corridor, living_room], center: [8.5, 4.6], width: 1.0}
  dining_arch:   {between: [kitchen, living_room], center: [5.5, 6.6], width: 0.9}

robot:
  start: [11.0, 3.8, 3.1416]        # outside, in front of the entrance
  entrance_door: entrance
  waiting_pose: [8.5, 5.4, 1.5708]  # the "robot waiting pose" in the living room
  radius: 0.3

operator:
  pose: [8.5, 6.5, -1.5708]          # facing the robot at its waiting pose

robot_facts:
  name: Justina
  team: Pumas
  lab: Bio-Robotics Laboratory, UNAM
  country: Mexico
  city: Mexico City

# Furniture. size is [width, depth] along the piece's own axes (yaw turns it);
# height is the surface objects stand on. stand_pose is where the robot
# stands to work at it, facing it. Categories as in figure 5-3.
locations:
  # office
  desk:         {room: office, center: [1.2, 0.4], size: [1.4, 0.7], height: 0.75, stand_pose: [1.2, 1.3, -1.5708], placement: true, beacon: true, category: snacks}
  drawer:       {room: office, center: [0.3, 2.2], size: [0.5, 0.5], height: 0.6, stand_pose: [1.0, 2.2, 3.1416], placement: true}
  # bathroom (the thesis's commands look for objects there)
  bathroom shelf: {room: bathroom, center: [5.0, 0.3], size: [0.6, 0.35], height: 0.9, stand_pose: [5.0, 1.0, -1.5708], placement: true}
  # bedroom
  bed:          {room: bedroom, center: [8.95, 1.1], size: [2.0, 1.6], height: 0.5, stand_pose: [7.3, 1.1, 0.0], beacon: true, manipulable: false}
  bedside:      {room: bedroom, center: [9.6, 2.35], size: [0.6, 0.45], height: 0.55, stand_pose: [8.75, 2.35, 0.0], placement: true, category: candies}
  # kitchen
  bar:          {room: kitchen, center: [0.3, 5.6], size: [0.5, 1.2], height: 1.0, stand_pose: [1.1, 5.6, 3.1416], placement: true}
  cupboard:     {room: kitchen, center: [0.8, 7.7], size: [1.0, 0.5], height: 0.9, stand_pose: [0.8, 6.9, 1.5708], placement: true}
  sink:         {room: kitchen, center: [2.2, 7.65], size: [0.8, 0.6], height: 0.9, stand_pose: [2.2, 6.8, 1.5708], placement: true, beacon: true, category: containers}
  bookcase:     {room: kitchen, center: [3.5, 7.75], size: [0.9, 0.4], height: 0.8, stand_pose: [3.5, 7.0, 1.5708], placement: true, category: drinks}
  sideshelf:    {room: kitchen, center: [4.8, 7.75], size: [0.8, 0.4], height: 0.9, stand_pose: [4.8, 7.0, 1.5708], placement: true, category: food}
  dining_table: {room: kitchen, center: [2.6, 5.8], size: [1.2, 0.8], height: 0.75, stand_pose: [2.6, 6.75, -1.5708], placement: true, beacon: true}
  kitchen_table: {room: kitchen, center: [4.4, 5.6], size: [1.0, 0.7], height: 0.75, stand_pose: [4.4, 6.55, -1.5708], placement: true, beacon: true}
  # living room
  tv_stand:     {room: living_room, center: [7.2, 7.7], size: [1.2, 0.45], height: 0.5, stand_pose: [7.2, 6.9, 1.5708], placement: true, beacon: true}
  living_shelf: {room: living_room, center: [9.75, 7.2], size: [0.4, 1.0], height: 0.8, stand_pose: [9.0, 7.2, 0.0], placement: true, category: toiletries}
  living_table: {room: living_room, center: [7.0, 5.8], size: [1.0, 0.6], height: 0.45, stand_pose: [7.0, 6.65, -1.5708], placement: true, beacon: true}
  # where "throw it in the trash" puts things (not in figure 5-3: the 2024 commands need one)
  trash_bin:    {room: living_room, center: [9.15, 7.75], size: [0.35, 0.35], height: 0.5, stand_pose: [9.1, 6.95, 1.5708], placement: true, trash_bin: true}
  # corridor
  cabinet:      {room: corridor, center: [4.5, 4.35], size: [0.8, 0.4], height: 0.8, stand_pose: [4.5, 3.6, 1.5708], placement: true, beacon: true}

# The generator's categories, where their objects usually are, and how commands name one of
# them ("a drink") and many ("drinks"; the plural is the category's name unless given).
categories:
  snacks:     {default_location: desk, singular: snack}
  candies:    {default_location: bedside, singular: candy}
  food:       {default_location: sideshelf}
  drinks:     {default_location: bookcase, singular: drink}
  toiletries: {default_location: living_shelf, singular: toiletry}
  containers: {default_location: sink, singular: container}

# kind: known (the robot was trained on it) or alike (a look-alike).
# size [x, y, z] m; for a cylinder x = y = diameter. start: the placement the
# object stands on when the scene is reset. Most start at their category's
# place; the thesis's command objects start where its commands look for them.
objects:
  chips:        {category: snacks, kind: known, shape: box, size: [0.15, 0.06, 0.22], start: desk, mass: 0.15}
  pretzels:     {category: snacks, kind: known, shape: box, size: [0.14, 0.05, 0.2], start: desk, mass: 0.2}
  pringles:     {category: snacks, kind: known, shape: cylinder, size: [0.075, 0.075, 0.23], start: bedside, mass: 0.2}
  choco_syrup:  {category: candies, kind: known, shape: cylinder, size: [0.07, 0.07, 0.2], start: bedside, mass: 0.5}
  bisquits:     {category: candies, kind: known, shape: box, size: [0.12, 0.05, 0.18], start: bedside, mass: 0.2}
  baby_sweets:  {category: candies, kind: alike, shape: box, size: [0.1, 0.04, 0.12], start: bedside, mass: 0.1}
  egg:          {category: candies, kind: known, shape: sphere, size: [0.05, 0.05, 0.06], start: bedside, mass: 0.06}
  apple:        {category: food, kind: alike, shape: sphere, size: [0.08, 0.08, 0.08], start: sideshelf, mass: 0.2}
  paprika:      {category: food, kind: alike, shape: sphere, size: [0.08, 0.08, 0.09], start: sideshelf, mass: 0.15}
  pumper_nickel: {category: food, kind: known, shape: box, size: [0.1, 0.08, 0.15], start: sideshelf, mass: 0.5}
  soup:         {category: food, kind: known, shape: cylinder, size: [0.075, 0.075, 0.1], start: desk, mass: 0.4}
  tea:          {category: drinks, kind: known, shape: box, size: [0.12, 0.07, 0.08], start: bookcase, mass: 0.1}
  beer:         {category: drinks, kind: known, shape: cylinder, size: [0.066, 0.066, 0.17], start: bookcase, mass: 0.5}
  coke:         {category: drinks, kind: known, shape: cylinder, size: [0.066, 0.066, 0.12], start: kitchen_table, mass: 0.35}
  coconut_milk: {category: drinks, kind: known, shape: cylinder, size: [0.075, 0.075, 0.11], start: bookcase, mass: 0.4}
  shampoo:      {category: toiletries, kind: known, shape: cylinder, size: [0.06, 0.06, 0.2], start: living_shelf, mass: 0.3}
  soap:         {category: toiletries, kind: known, shape: box, size: [0.09, 0.06, 0.04], start: living_shelf, mass: 0.1}
  cloth:        {category: toiletries, kind: alike, shape: box, size: [0.15, 0.1, 0.03], start: living_shelf, mass: 0.05}
  sponge:       {category: toiletries, kind: known, shape: box, size: [0.1, 0.07, 0.04], start: bedside, mass: 0.02}
  bowl:         {category: containers, kind: known, shape: cylinder, size: [0.16, 0.16, 0.07], start: sink, mass: 0.3}
  tray:         {category: containers, kind: known, shape: box, size: [0.3, 0.22, 0.03], start: sink, mass: 0.4}
  plate:        {category: containers, kind: known, shape: cylinder, size: [0.22, 0.22, 0.02], start: sink, mass: 0.3}

# People: the 2016 generator's twenty names plus the thesis's anna and alfred.
# pose: the standing spot [x, y, yaw]. present: false means known by name but
# not in the scene until a scenario stages them there (their pose is where
# staging puts them by default). arrives_at: simulated second they appear.
# posture (standing unless given), gesture and clothes are what the simulator
# shows (the 2016 generator's "rising left arm" is raising_left_arm); the
# robot believes them only once it has seen them.
people:
  anna:      {gender: female, room: kitchen, pose: [5.1, 4.95, 3.1416], clothes: {colour: red, garment: blouse}}
  alfred:    {gender: male, room: office, pose: [3.0, 0.8, 3.1416], clothes: {colour: blue, garment: shirt}}
  emma:      {gender: female, room: bedroom, pose: [6.0, 0.6, 0.0], clothes: {colour: yellow, garment: sweater}}
  # noah waves with his right arm held out to the side: his spot keeps it clear of the south wall
  noah:      {gender: male, room: living_room, pose: [6.0, 5.45, 0.0], gesture: waving, clothes: {colour: black, garment: jacket}}
  james:     {gender: male, room: bathroom, pose: [4.0, 0.6, 1.5708], clothes: {colour: white, garment: t_shirt}}
  william:   {gender: male, room: living_room, pose: [9.5, 5.1, 3.1416], arrives_at: 90.0,
              route: [[9.5, 5.1], [9.5, 6.1], [9.0, 5.1]], clothes: {colour: gray, garment: coat}}
  taylor:    {gender: female, room: office, pose: [3.0, 2.0, 3.1416], gesture: waving, clothes: {colour: orange, garment: t_shirt}, present: false}
  sophia:    {gender: female, room: kitchen, pose: [3.55, 4.95, 1.5708], posture: sitting, present: false}
  isabella:  {gender: female, room: living_room, pose: [9.5, 5.1, 3.1416], clothes: {colour: blue, garment: coat}, present: false}
  ava:       {gender: female, room: bedroom, pose: [6.0, 1.6, 0.0], posture: lying, present: false}
  robin:     {gender: female, room: living_room, pose: [9.5, 6.0, 3.1416], gesture: raising_left_arm, present: false}
  emily:     {gender: female, room: bathroom, pose: [4.0, 1.8, 0.0], present: false}
  angel:     {gender: female, room: kitchen, pose: [0.45, 6.8, 0.0], posture: sitting, present: false}
  madison:   {gender: female, room: living_room, pose: [5.9, 7.4, -1.5708], gesture: pointing_left, clothes: {colour: white, garment: blouse}, present: false}
  charlotte: {gender: female, room: corridor, pose: [0.5, 3.8, 0.0], present: false}
  liam:      {gender: male, room: office, pose: [0.6, 1.35, 0.0], present: false}
  mason:     {gender: male, room: kitchen, pose: [2.6, 5.0, 2.79], present: false}
  jacob:     {gender: male, room: bedroom, pose: [7.0, 0.5, 1.5708], gesture: raising_right_arm, present: false}
  ethan:     {gender: male, room: bathroom, pose: [5.0, 1.8, 3.1416], clothes: {colour: black, garment: sweater}, present: false}
  michael:   {gender: male, room: office, pose: [2.6, 1.5, 3.1416], gesture: pointing_right, clothes: {colour: blue, garment: jacket}, present: false}
  alexander: {gender: male, room: corridor, pose: [9.1, 3.4, 3.04], present: false}
  daniel:    {gender: male, room: living_room, pose: [7.0, 5.0, 1.5708], posture: sitting, clothes: {colour: red, garment: sweater}, present: false}

# Other spellings people and data use, mapped to canonical names.
aliases:
  dinning table: dining_table      # the thesis's spelling (figure 5-3)
  bedsides: bedside                # the thesis's figure 5-3
  spponge: sponge                  # the 2016 generator's spelling
  dining room: kitchen             # the generator's room for food (see the top of the file)
  dining area: kitchen
  hallway: corridor
  hall: corridor
  lounge: living_room
  television stand: tv_stand
  tv: tv_stand
  side shelf: sideshelf
  book case: bookcase
  bedside table: bedside
  night stand: bedside
  nightstand: bedside
  coca cola: coke
  cola: coke
  crisps: chips
  biscuits: bisquits
  chocolate syrup: choco_syrup
  pumpernickel: pumper_nickel
  trash can: trash_bin
  garbage can: trash_bin
  front door: entrance
  entrance door: entrance

# The questions people ask (the 2016 generator's, answers as it gives them).
questions:
- q: Who are the inventors of the C programming language?
  a: Ken Thompson and Dennis Ritchie
- q: Who is the inventor of the Python programming language?
  a: Guido van Rossum
- q: Which robot was the star in the movie Wall-E?
  a: Wall-E
- q: Where does the term computer bug come from?
  a: From a moth trapped in a relay
- q: What is the name of the round robot in the new Star Wars movie?
  a: BB-8
- q: How many curry sausages are eaten in Germany each year?
  a: About 800 million currywurst every year
- q: Who is president of the galaxy in The Hitchhiker's Guide to the Galaxy?
  a: Zaphod Beeblebrox
- q: Which robot is the love interest in Wall-E?
  a: EVE
- q: Which company makes ASIMO?
  a: Honda
- q: What company makes Big Dog?
  a: Boston Dynamics
- q: What is the funny clumsy character of the Star Wars prequals?
  a: Jar-Jar Binks
- q: How many people live in the Germany?
  a: A little over 80 million
- q: What are the colours of the German flag?
  a: Black red and yellow
- q: What city is the capital of the Germany?
  a: Berlin
- q: How many arms do you have?
  a: I have two arms.
- q: What is the heaviest element?
  a: Plutonium when measured by the mass of the element but Osmium is densest
- q: What did Alan Turing create?
  a: Many things like Turing machines and the Turing test
- q: Who is the helicopter pilot in the A-Team?
  a: Captain Howling Mad Murdock
- q: What Apollo was the last to land on the moon?
  a: Apollo 17
- q: Who was the last man to step on the moon?
  a: Gene Cernan
- q: In which county is the play of Hamlet set?
  a: Denmark
- q: What are names of Donald Duck's nephews?
  a: Huey Dewey and Louie Duck
- q: How many metres are in a mile?
  a: About 1609 metres
- q: Name a dragon in The Lord of the Rings?
  a: Smaug
- q: Who is the Chancellor of Germany?
  a: Angela Merkel
- q: Who developed the first industrial robot?
  a: The American physicist Joseph Engelberg. He is also considered the father of robotics.
- q: What's the difference between a cyborg and an android?
  a: Cyborgs are biological being with electromechanical enhancements. Androids are human-shaped robots.
- q: Do you know any cyborg?
  a: Professor Kevin Warwick. He implanted a chip in in his left arm to remotely operate doors an artificial hand and an electronic wheelchair.
- q: In which city is this year's RoboCup hosted?
  a: In Leipzig Germany.
- q: Which city hosted last year's RoboCup?
  a: In Hefei China.
- q: In which city will next year's RoboCup be hosted?
  a: It hasn't been announced yet.
- q: Name the main rivers surrounding Leipzig
  a: The Parthe Pleisse and the White Elster.
- q: What is the Cospudener See?
  a: The Cospudener See is a lake situated south of Leipzig on the site of a former open cast mine.
- q: Where started the peaceful revolution of 1989?
  a: The peaceful revolution started in September 4 1989 in Leipzig at the St. Nicholas Church.
- q: Where is the world's oldest trade fair hosted?
  a: The world's oldest trade fair is in Leipzig.
- q: Where is one of the world's largest dark music festivals hosted?
  a: Leipzig hosts one of the world's largest dark music festivals.
- q: Where is Europe's oldest continuous coffee shop hosted?
  a: Europe's oldest continuous coffee shop is in Leipzig.
- q: Name one of the greatest German composers
  a: Johann Sebastian Bach.
- q: Where is Johann Sebastian Bach buried?
  a: Johann Sebastian Bach is buried in St. Thomas' Church here in Leipzig.
- q: Do you have dreams?
  a: I dream of Electric Sheep.
- q: Hey what's up?
  a: I don't know since I've never been there.
- q: There are seven days in a week. True or false?
  a: True there are seven days in a week.
- q: There are eleven days in a week. True or false?
  a: False there are seven days in a week not eleven.
- q: January has 31 days. True or false?
  a: True January has 31 days.
- q: January has 28 days. True or false?
  a: False January has 31 days not 28.
- q: February has 28 days. True or false?
  a: True but in leap-years has 29.
- q: February has 31 days. True or false?
  a: False February has either 28 or 29 days. Depend on the year.
- q: Who used first the word Robot?
  a: The word robot was first used by Czech writer Karel Capek.
- q: What origin has the word Robot?
  a: The Czech word robota that means forced work or labour
