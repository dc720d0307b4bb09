# Lakeview House: a single-storey home of 12 m x 9 m with six rooms around a
# 2 m-wide north-south hall. The front door is in the hall's south wall; the
# referee opens it 5 s after the start.
#
#   y=9 +-------------------+--+--+------------------+
#       | media     bookcase|  coat| worktop  fridge |
#       | console           | cupbd|                  |
#       |c                  |     kitchen_door        |
#       |o  LOUNGE   low    |lounge|   KITCHEN  table |
#       |u          table   |_door |                  |
#   y=5 |c                  | HALL +------------------+
#   y=4 +-------------------+      |filing   STUDY desk|
#       | bedside           |  study_door              |
#       |  cabinet          |      +------------------+ y=2.5
#       | bed   BEDROOM     |bedroom_door  BATHROOM tub|
#       |            armoire|      |bathroom_door basin|
#   y=0 +-------------------+front-+------------------+
#      x=0                  5 door 7                 12
name: lakeview_house
description: >
  A six-room family home for a new venue: hall, lounge, kitchen, bedroom,
  study and bathroom, fifteen pieces of furniture, twelve residents and guests.

rooms:
  hall:     {outline: [[5.0, 0.0], [7.0, 0.0], [7.0, 9.0], [5.0, 9.0]], stand_pose: [6.0, 5.2, 1.5708]}
  lounge:   {outline: [[0.0, 4.0], [5.0, 4.0], [5.0, 9.0], [0.0, 9.0]], stand_pose: [3.8, 5.0, 3.1416]}
  kitchen:  {outline: [[7.0, 5.0], [12.0, 5.0], [12.0, 9.0], [7.0, 9.0]], stand_pose: [11.0, 6.2, 3.1416]}
  bedroom:  {outline: [[0.0, 0.0], [5.0, 0.0], [5.0, 4.0], [0.0, 4.0]], stand_pose: [2.8, 0.7, 0.0]}
  study:    {outline: [[7.0, 2.5], [12.0, 2.5], [12.0, 5.0], [7.0, 5.0]], stand_pose: [8.3, 3.75, 0.0]}
  bathroom: {outline: [[7.0, 0.0], [12.0, 0.0], [12.0, 2.5], [7.0, 2.5]], stand_pose: [9.7, 1.9, 0.0]}

doors:
  front_door:    {between: [hall, outside], center: [6.0, 0.0], width: 1.0, opens_at: 5.0, entrance: true}
  lounge_door:   {between: [hall, lounge], center: [5.0, 6.5], width: 1.0}
  kitchen_door:  {between: [hall, kitchen], center: [7.0, 7.0], width: 1.0}
  bedroom_door:  {between: [hall, bedroom], center: [5.0, 2.0], width: 1.0}
  study_door:    {between: [hall, study], center: [7.0, 3.75], width: 1.0}
  bathroom_door: {between: [hall, bathroom], center: [7.0, 1.25], width: 1.0}

robot:
  start: {x: 6.0, y: -1.0, yaw: 1.5708}
  entrance_door: front_door
  waiting_pose: [1.2, 4.7, 0.0]
  radius: 0.3

operator:
  pose: [2.1, 4.7, 3.1416]

robot_facts:
  name: Wren
  team: Lakeside Automata
  country: Canada
  university: Northshore Polytechnic
  age: two years

locations:
  # hall: a tall coat cupboard against the hall's north end wall
  coat_cupboard:   {room: hall, center: [6.0, 8.7], size: [1.2, 0.4], height: 2.0, stand_pose: [6.0, 7.9, 1.5708], beacon: true}
  # lounge
  couch:           {room: lounge, center: [0.5, 6.5], size: [2.0, 0.8], height: 0.45, yaw: 1.5708, stand_pose: [1.6, 6.5, 3.1416], beacon: true, manipulable: false}
  low_table:       {room: lounge, center: [3.0, 6.5], size: [0.6, 1.0], height: 0.45, stand_pose: [3.0, 5.3, 1.5708], placement: true, category: snacks}
  media_console:   {room: lounge, center: [1.8, 8.75], size: [1.4, 0.4], height: 0.5, stand_pose: [1.8, 7.9, 1.5708], placement: true, category: gadgets}
  bookcase:        {room: lounge, center: [4.4, 8.7], size: [1.0, 0.4], height: 2.0, stand_pose: [4.4, 7.8, 1.5708], beacon: true}
  # kitchen
  refrigerator:    {room: kitchen, center: [11.55, 8.55], size: [0.7, 0.7], height: 1.8, stand_pose: [11.55, 7.6, 1.5708], beacon: true}
  worktop:         {room: kitchen, center: [9.5, 8.6], size: [1.8, 0.6], height: 0.9, stand_pose: [9.5, 7.6, 1.5708], placement: true, category: drinks}
  breakfast_table: {room: kitchen, center: [9.8, 6.4], size: [1.2, 0.8], height: 0.75, stand_pose: [8.5, 6.4, 0.0], placement: true, beacon: true, category: fruit}
  # bedroom
  double_bed:      {room: bedroom, center: [1.1, 2.0], size: [2.0, 1.6], height: 0.5, stand_pose: [2.8, 2.0, 3.1416], beacon: true, manipulable: false}
  bedside_cabinet: {room: bedroom, center: [0.35, 3.4], size: [0.5, 0.5], height: 0.6, stand_pose: [1.3, 3.4, 3.1416], placement: true, category: gadgets}
  armoire:         {room: bedroom, center: [4.3, 0.4], size: [1.0, 0.6], height: 2.0, stand_pose: [4.3, 1.4, -1.5708], beacon: true}
  # study
  writing_desk:    {room: study, center: [11.55, 3.75], size: [1.4, 0.7], height: 0.75, yaw: 1.5708, stand_pose: [10.5, 3.75, 0.0], placement: true, beacon: true, category: stationery}
  filing_cabinet:  {room: study, center: [9.0, 4.7], size: [0.8, 0.45], height: 0.7, stand_pose: [9.0, 3.8, 1.5708], placement: true, category: stationery}
  # bathroom
  bathtub:         {room: bathroom, center: [11.5, 1.25], size: [1.7, 0.75], height: 0.55, yaw: 1.5708, stand_pose: [10.4, 1.25, 0.0], beacon: true, manipulable: false}
  basin:           {room: bathroom, center: [9.0, 0.3], size: [0.6, 0.45], height: 0.85, stand_pose: [9.0, 1.2, -1.5708], placement: true, category: toiletries}

categories:
  fruit:      {default_location: breakfast_table}
  drinks:     {default_location: worktop}
  snacks:     {default_location: low_table}
  stationery: {default_location: writing_desk}
  toiletries: {default_location: basin}
  gadgets:    {default_location: media_console}

objects:
  pear:         {category: fruit, kind: known, shape: sphere, size: [0.08, 0.08, 0.08], start: breakfast_table, mass: 0.18}
  plum:         {category: fruit, kind: alike, shape: sphere, size: [0.05, 0.05, 0.05], start: breakfast_table, mass: 0.06}
  kefir:        {category: drinks, kind: known, shape: box, size: [0.07, 0.07, 0.2], start: worktop, mass: 0.5}
  tonic_water:  {category: drinks, kind: known, shape: cylinder, size: [0.065, 0.065, 0.16], start: worktop, mass: 0.35}
  pretzels:     {category: snacks, kind: alike, shape: box, size: [0.18, 0.06, 0.25], start: low_table, mass: 0.2}
  rice_cakes:   {category: snacks, kind: known, shape: cylinder, size: [0.1, 0.1, 0.15], start: low_table, mass: 0.12}
  stapler:      {category: stationery, kind: known, shape: box, size: [0.16, 0.04, 0.06], start: writing_desk, mass: 0.25}
  highlighter:  {category: stationery, kind: alike, shape: cylinder, size: [0.02, 0.02, 0.12], start: filing_cabinet, mass: 0.02}
  shampoo:      {category: toiletries, kind: known, shape: cylinder, size: [0.06, 0.06, 0.2], start: basin, mass: 0.4}
  soap_bar:     {category: toiletries, kind: alike, shape: box, size: [0.09, 0.06, 0.03], start: basin, mass: 0.1}
  remote_control: {category: gadgets, kind: known, shape: box, size: [0.18, 0.05, 0.03], start: media_console, mass: 0.15}
  earbuds_case: {category: gadgets, kind: alike, shape: box, size: [0.06, 0.05, 0.03], mass: 0.05}


people:
  amara:   {gender: female, room: lounge, pose: [0.6, 8.2, 0.0], posture: sitting}
  bastian: {gender: male, room: lounge, pose: [3.3, 8.1, -1.5708], gesture: waving}
  keiko:   {gender: female, room: lounge, pose: [4.4, 4.5, 3.1416], route: [[4.4, 4.5], [2.2, 5.6]]}
  ines:    {gender: female, room: lounge, pose: [3.6, 6.0, 3.1416], present: false}
  chiara:  {gender: female, room: kitchen, pose: [10.0, 5.4, 1.5708], gesture: pointing left}
  dmitri:  {gender: male, room: kitchen, pose: [8.0, 8.4, 0.0], arrives_at: 60.0}
  elif:    {gender: female, room: bedroom, pose: [1.0, 0.6, 0.0], posture: lying}
  florian: {gender: male, room: bedroom, pose: [3.2, 3.4, 3.1416], present: false}
  greta:   {gender: female, room: study, pose: [10.4, 4.6, -1.5708], posture: sitting}
  luca:    {gender: male, room: study, pose: [9.6, 2.9, 1.5708], gesture: raising right arm}
  hamid:   {gender: male, room: hall, pose: [5.35, 4.5, 0.0], present: false}
  jonas:   {gender: male, room: bathroom, pose: [10.0, 0.6, 1.5708], present: false}

aliases:
  hallway: hall
  living room: lounge
  office: study
  fridge: refrigerator
  wardrobe: armoire
  sofa: couch
  washbasin: basin
  nightstand: bedside_cabinet
  entrance: front_door
  tv remote: remote_control

questions:
  - {q: "What is the name of the lake next to this house?", a: "The house looks over Silver Lake."}
  - {q: "How many rooms does this house have?", a: "It has six rooms."}
  - {q: "Which planet is closest to the sun?", a: "Mercury is the closest planet to the sun."}
  - {q: "How many legs does a spider have?", a: "A spider has eight legs."}
