# Birchwood Cottage: an evaluation house that no test, scenario or shipped
# arena uses. A single-storey home of 10 m x 8 m with five rooms: an entrance
# hallway along the west side, a study above it, a bedroom below it, and a
# large living room and a kitchen to the east. The front door is in the
# hallway's west wall; the referee opens it 3 s after the start.
#
# Frame: x east, y north, metres; yaw in radians (0 east, 1.5708 north,
# 3.1416 west, -1.5708 south). Outlines are wall centre lines.
#
#   y=8 +------------------+---------------------------------+
#       | bookshelf  writing | side table        couch         |
#       |            desk    |                                 |
#       |     STUDY     arm- |       LIVING ROOM      display  |
#       |               chair|           coffee       cabinet  |
#  y=5  +--study_door--------+           table                 |
#  front door   HALLWAY      living_door                       |
#       |     storage chest  |                                 |
#  y=3  +----bedroom_door----+----kitchen_door-----------------+
#       | nightstand         | waste bin          breakfast    |
#       |   bed              |        KITCHEN       table      |
#       |           dresser  | counter      pantry    fridge   |
#   y=0 +--------------------+---------------------------------+
#      x=0                   4                                 10
#
# The refrigerator is an under-counter one (0.9 m): a beacon, and what is said
# to be "at the refrigerator" stands on its top, within the arm's reach. The
# bed and the couch are beacons, not placements (nothing is taken from them).
name: birchwood_cottage
description: >
  An evaluation house no test uses: hallway, study, bedroom, living room and
  kitchen, sixteen pieces of furniture, nine residents and guests.

rooms:
  hallway:     {outline: [[0.0, 3.0], [4.0, 3.0], [4.0, 5.0], [0.0, 5.0]], stand_pose: [1.8, 4.0, 0.0]}
  study:       {outline: [[0.0, 5.0], [4.0, 5.0], [4.0, 8.0], [0.0, 8.0]], stand_pose: [1.8, 6.0, 0.0]}
  bedroom:     {outline: [[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]], stand_pose: [2.3, 2.2, -1.5708]}
  living room: {outline: [[4.0, 3.0], [10.0, 3.0], [10.0, 8.0], [4.0, 8.0]], stand_pose: [6.0, 4.2, 0.0]}
  kitchen:     {outline: [[4.0, 0.0], [10.0, 0.0], [10.0, 3.0], [4.0, 3.0]], stand_pose: [6.0, 2.0, 0.0]}

doors:
  front_door:   {between: [hallway, outside], center: [0.0, 4.0], width: 1.0, opens_at: 3.0, entrance: true}
  study_door:   {between: [hallway, study], center: [1.0, 5.0], width: 0.9}
  bedroom_door: {between: [hallway, bedroom], center: [2.2, 3.0], width: 0.9}
  living_door:  {between: [hallway, living room], center: [4.0, 4.0], width: 1.0}
  kitchen_door: {between: [living room, kitchen], center: [6.0, 3.0], width: 1.0}

robot:
  start: {x: -1.0, y: 4.0, yaw: 0.0}   # outside, a metre in front of the front door
  entrance_door: front_door
  waiting_pose: [5.0, 5.6, 1.5708]      # in the living room, facing the operator
  radius: 0.3

operator:
  pose: [5.0, 6.6, -1.5708]

robot_facts:
  name: Pip
  team: Birchwood Robotics
  lab: Birchwood Institute of Technology
  country: Canada
  city: Halifax

# Furniture. size is [width, depth] along the piece's own axes; height is the
# surface objects stand on; stand_pose is where the robot works at it.
locations:
  # hallway
  storage chest:    {room: hallway, center: [2.9, 4.73], size: [1.2, 0.4], height: 0.8, stand_pose: [2.9, 3.95, 1.5708], placement: true, category: cleaning supplies}
  # study
  writing desk:     {room: study, center: [2.0, 7.6], size: [1.4, 0.7], height: 0.75, stand_pose: [2.0, 6.7, 1.5708], placement: true, beacon: true, category: office supplies}
  bookshelf:        {room: study, center: [0.3, 6.3], size: [0.4, 1.2], height: 0.9, stand_pose: [1.2, 6.3, 3.1416], placement: true}
  armchair:         {room: study, center: [3.5, 5.6], size: [0.7, 0.7], height: 0.45, stand_pose: [2.5, 5.6, 0.0], beacon: true}
  # bedroom
  bed:              {room: bedroom, center: [1.05, 1.0], size: [1.9, 1.5], height: 0.5, stand_pose: [2.7, 1.5, 3.1416], beacon: true, manipulable: false}
  nightstand:       {room: bedroom, center: [0.35, 2.2], size: [0.5, 0.45], height: 0.55, stand_pose: [1.2, 2.2, 3.1416], placement: true}
  dresser:          {room: bedroom, center: [3.3, 0.3], size: [1.0, 0.4], height: 0.8, stand_pose: [3.3, 1.2, -1.5708], placement: true}
  # living room
  couch:            {room: living room, center: [7.0, 7.55], size: [2.0, 0.8], height: 0.45, stand_pose: [7.0, 6.5, 1.5708], beacon: true, manipulable: false}
  coffee table:     {room: living room, center: [7.0, 5.6], size: [1.0, 0.6], height: 0.45, stand_pose: [7.0, 4.7, 1.5708], placement: true, beacon: true, category: fruits}
  display cabinet:  {room: living room, center: [9.75, 5.5], size: [0.4, 1.2], height: 0.9, stand_pose: [8.9, 5.5, 0.0], placement: true}
  side table:       {room: living room, center: [4.35, 7.6], size: [0.5, 0.5], height: 0.55, stand_pose: [5.3, 7.6, 3.1416], placement: true}
  # kitchen
  counter:          {room: kitchen, center: [5.3, 0.35], size: [1.4, 0.6], height: 0.9, stand_pose: [5.3, 1.3, -1.5708], placement: true, category: dishes}
  pantry:           {room: kitchen, center: [7.6, 0.3], size: [1.0, 0.5], height: 1.0, stand_pose: [7.6, 1.15, -1.5708], placement: true, category: snacks}
  refrigerator:     {room: kitchen, center: [9.6, 0.6], size: [0.7, 0.7], height: 0.9, stand_pose: [8.6, 0.6, 0.0], beacon: true}
  breakfast table:  {room: kitchen, center: [8.5, 2.2], size: [1.2, 0.7], height: 0.75, stand_pose: [8.5, 1.3, 1.5708], placement: true, beacon: true, category: drinks}
  # where "throw it in the trash" puts things
  waste bin:        {room: kitchen, center: [4.6, 2.7], size: [0.4, 0.4], height: 0.5, stand_pose: [4.6, 1.8, 1.5708], placement: true, trash_bin: true}

categories:
  drinks:            {default_location: breakfast table, singular: drink}
  snacks:            {default_location: pantry, singular: snack}
  fruits:            {default_location: coffee table, singular: fruit}
  cleaning supplies: {default_location: storage chest, singular: cleaning supply}
  dishes:            {default_location: counter, singular: dish}
  office supplies:   {default_location: writing desk, singular: office supply}

objects:
  # drinks
  apple juice:     {category: drinks, kind: known, shape: box, size: [0.07, 0.07, 0.2], start: breakfast table, mass: 1.0}
  sparkling water: {category: drinks, kind: known, shape: cylinder, size: [0.08, 0.08, 0.28], start: breakfast table, mass: 0.8}
  iced tea:        {category: drinks, kind: alike, shape: cylinder, size: [0.066, 0.066, 0.12], start: breakfast table, mass: 0.35}
  milk:            {category: drinks, kind: known, shape: box, size: [0.09, 0.09, 0.22], start: counter, mass: 1.05}
  # snacks
  cookies:         {category: snacks, kind: known, shape: box, size: [0.2, 0.05, 0.14], start: pantry, mass: 0.3}
  granola bar:     {category: snacks, kind: known, shape: box, size: [0.12, 0.035, 0.02], start: pantry, mass: 0.04}
  popcorn:         {category: snacks, kind: alike, shape: box, size: [0.15, 0.08, 0.2], start: pantry, mass: 0.1}
  # fruits
  banana:          {category: fruits, kind: known, shape: box, size: [0.18, 0.04, 0.04], start: coffee table, mass: 0.12}
  pear:            {category: fruits, kind: known, shape: sphere, size: [0.07, 0.07, 0.1], start: coffee table, mass: 0.18}
  lemon:           {category: fruits, kind: alike, shape: sphere, size: [0.06, 0.06, 0.07], start: coffee table, mass: 0.1}
  peach:           {category: fruits, kind: alike, shape: sphere, size: [0.07, 0.07, 0.07], start: display cabinet, mass: 0.15}
  # cleaning supplies
  dish soap:       {category: cleaning supplies, kind: known, shape: cylinder, size: [0.06, 0.06, 0.22], start: storage chest, mass: 0.5}
  scrub brush:     {category: cleaning supplies, kind: known, shape: box, size: [0.18, 0.06, 0.05], start: storage chest, mass: 0.15}
  detergent:       {category: cleaning supplies, kind: alike, shape: box, size: [0.15, 0.08, 0.25], start: storage chest, mass: 1.2}
  # dishes
  mug:             {category: dishes, kind: known, shape: cylinder, size: [0.08, 0.08, 0.1], start: counter, mass: 0.3}
  saucer:          {category: dishes, kind: known, shape: cylinder, size: [0.15, 0.15, 0.02], start: counter, mass: 0.2}
  cereal bowl:     {category: dishes, kind: alike, shape: cylinder, size: [0.15, 0.15, 0.06], start: counter, mass: 0.25}
  # office supplies
  stapler:         {category: office supplies, kind: known, shape: box, size: [0.15, 0.04, 0.06], start: writing desk, mass: 0.3}
  notebook:        {category: office supplies, kind: known, shape: box, size: [0.21, 0.15, 0.015], start: writing desk, mass: 0.25}
  marker:          {category: office supplies, kind: alike, shape: cylinder, size: [0.02, 0.02, 0.13], start: bookshelf, mass: 0.02}

# People: six in the house from the start, one who comes home later, and two
# the scenarios place (present: false). posture, gesture and clothes are what
# the simulator shows.
people:
  sara:   {gender: female, room: kitchen, pose: [6.9, 2.5, 3.1416], gesture: waving, clothes: {colour: red, garment: blouse},
           route: [[6.9, 2.5], [6.0, 2.0], [6.0, 4.0], [5.5, 4.5]]}
  jonas:  {gender: male, room: living room, pose: [9.3, 7.2, 3.1416], posture: sitting, clothes: {colour: blue, garment: sweater}}
  mia:    {gender: female, room: study, pose: [3.4, 7.3, 3.1416], gesture: pointing_left, clothes: {colour: yellow, garment: t_shirt}}
  omar:   {gender: male, room: bedroom, pose: [3.5, 2.3, 3.1416], gesture: raising_right_arm, clothes: {colour: black, garment: jacket}}
  elena:  {gender: female, room: living room, pose: [8.2, 3.9, 3.1416], posture: lying, clothes: {colour: gray, garment: coat}}
  felix:  {gender: male, room: study, pose: [0.6, 7.5, 0.0], gesture: raising_left_arm, clothes: {colour: orange, garment: shirt}}
  nora:   {gender: female, room: living room, pose: [9.2, 4.0, 3.1416], arrives_at: 60.0, gesture: pointing_right,
           clothes: {colour: white, garment: sweater}}
  victor: {gender: male, room: kitchen, pose: [9.5, 2.6, 3.1416], posture: sitting, clothes: {colour: blue, garment: jacket}, present: false}
  lucia:  {gender: female, room: study, pose: [3.3, 6.6, 3.1416], posture: lying, clothes: {colour: white, garment: t_shirt}, present: false}

aliases:
  fridge: refrigerator
  trash can: waste bin
  trash bin: waste bin
  sofa: couch
  entrance hall: hallway
  lounge: living room
  kitchen table: breakfast table
  desk: writing desk
  juice: apple juice
  front entrance: front_door

questions:
  - {q: "What is the capital of Canada?", a: "Ottawa."}
  - {q: "How many provinces does Canada have?", a: "Ten provinces and three territories."}
  - {q: "What is the largest ocean on Earth?", a: "The Pacific Ocean."}
  - {q: "How many legs does a spider have?", a: "Eight."}
  - {q: "Which planet is known as the red planet?", a: "Mars."}
