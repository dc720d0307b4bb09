# A second, deliberately different arena: a small harbour-side flat of
# 8 m x 6 m. It shares no word with leipzig_2016, so tests that load it show
# that nothing in the code is tied to one arena's vocabulary.
#
#   y=6 +--------------+-------------------+
#       | pail pantry  | navigation console|
#       | counter      |             sofa  |
#       |   GALLEY     |   SALOON          |
#  y=3.4+---hatch------+------hatch--------+
#       |   VESTIBULE                      gangway -> outside
#  y=2  +-----hatch----+-------hatch-------+
#       | locker  bunk |  WASHROOM  vanity |
#   y=0 +--------------+-------------------+
#      x=0            4.5                  8
name: harbour_flat
description: A small harbour-side flat for tests (no shared vocabulary with leipzig_2016).

rooms:
  galley:    {outline: [[0.0, 3.4], [3.5, 3.4], [3.5, 6.0], [0.0, 6.0]], stand_pose: [1.8, 4.3, 1.5708]}
  saloon:    {outline: [[3.5, 3.4], [8.0, 3.4], [8.0, 6.0], [3.5, 6.0]], stand_pose: [5.3, 4.3, 0.0]}
  vestibule: {outline: [[0.0, 2.0], [8.0, 2.0], [8.0, 3.4], [0.0, 3.4]], stand_pose: [4.0, 2.7, 0.0]}
  cabin:     {outline: [[0.0, 0.0], [4.5, 0.0], [4.5, 2.0], [0.0, 2.0]], stand_pose: [1.5, 1.4, 0.0]}
  washroom:  {outline: [[4.5, 0.0], [8.0, 0.0], [8.0, 2.0], [4.5, 2.0]], stand_pose: [5.5, 1.0, 0.0]}

doors:
  gangway:        {between: [vestibule, outside], center: [8.0, 2.7], width: 1.0, opens_at: 1.0, entrance: true}
  galley_hatch:   {between: [vestibule, galley], center: [1.5, 3.4], width: 0.9}
  saloon_hatch:   {between: [vestibule, saloon], center: [6.0, 3.4], width: 0.9}
  cabin_hatch:    {between: [vestibule, cabin], center: [2.0, 2.0], width: 0.9}
  washroom_hatch: {between: [vestibule, washroom], center: [6.0, 2.0], width: 0.9}

robot:
  start: {x: 9.0, y: 2.7, yaw: 3.1416}
  entrance_door: gangway
  waiting_pose: [6.0, 4.2, 1.5708]

operator:
  pose: [6.0, 5.1, -1.5708]

robot_facts:
  name: Skipper
  team: Harbour Crew
  country: Norway

locations:
  counter:            {room: galley, center: [0.3, 4.7], size: [0.5, 1.2], height: 0.9, stand_pose: [1.1, 4.7, 3.1416], placement: true, category: provisions}
  pantry:             {room: galley, center: [2.0, 5.75], size: [1.0, 0.4], height: 1.0, stand_pose: [2.0, 5.0, 1.5708], placement: true, category: beverages}
  slop_pail:          {room: galley, center: [0.9, 5.75], size: [0.35, 0.35], height: 0.45, stand_pose: [0.95, 4.95, 1.5708], placement: true, trash_bin: true}
  navigation_console: {room: saloon, center: [5.0, 5.75], size: [1.2, 0.4], height: 0.8, stand_pose: [5.0, 5.0, 1.5708], placement: true, beacon: true, category: instruments}
  sofa:               {room: saloon, center: [7.6, 4.6], size: [0.6, 1.4], height: 0.45, stand_pose: [6.7, 4.6, 0.0], beacon: true, manipulable: false}
  bunk:               {room: cabin, center: [3.4, 1.0], size: [1.9, 0.9], height: 0.5, stand_pose: [1.8, 1.0, 0.0], beacon: true, manipulable: false}
  locker:             {room: cabin, center: [0.3, 0.8], size: [0.5, 0.6], height: 0.7, stand_pose: [1.1, 0.8, 3.1416], placement: true, category: linens}
  vanity:             {room: washroom, center: [7.7, 1.0], size: [0.5, 0.8], height: 0.85, stand_pose: [6.9, 1.0, 0.0], placement: true, category: grooming}

categories:
  provisions:  {default_location: counter, singular: provision}
  beverages:   {default_location: pantry, singular: beverage}
  instruments: {default_location: navigation_console, singular: instrument}
  linens:      {default_location: locker, singular: linen}
  grooming:    {default_location: vanity, singular: grooming item, plural: grooming items}

objects:
  crackers:   {category: provisions, kind: known, shape: box, size: [0.15, 0.05, 0.2], start: counter}
  oatmeal:    {category: provisions, kind: alike, shape: cylinder, size: [0.1, 0.1, 0.18], start: counter}
  lemonade:   {category: beverages, kind: known, shape: cylinder, size: [0.07, 0.07, 0.2], start: pantry}
  cider:      {category: beverages, kind: known, shape: cylinder, size: [0.066, 0.066, 0.12], start: pantry}
  compass:    {category: instruments, kind: known, shape: cylinder, size: [0.1, 0.1, 0.04], start: navigation_console}
  towel:      {category: linens, kind: alike, shape: box, size: [0.2, 0.15, 0.05], start: locker}
  pillowcase: {category: linens, kind: known, shape: box, size: [0.2, 0.15, 0.02]}
  toothpaste: {category: grooming, kind: known, shape: box, size: [0.18, 0.04, 0.04], start: vanity}
  comb:       {category: grooming, kind: known, shape: box, size: [0.15, 0.03, 0.01], start: vanity}

people:
  marta:  {gender: female, room: galley, pose: [3.0, 3.9, 3.1416], gesture: waving, clothes: {colour: yellow, garment: coat}}
  oskar:  {gender: male, room: saloon, pose: [4.1, 3.9, 0.0], posture: sitting, gesture: raising right arm, clothes: {colour: blue, garment: sweater}}
  ingrid: {gender: female, room: cabin, pose: [1.0, 1.7, 0.0], posture: lying, present: false}

aliases:
  kitchenette: galley
  loo: washroom
  gangplank: gangway
  sea chest: locker
  waste pail: slop_pail

questions:
  - {q: "How many knots is a nautical mile per hour?", a: "One knot is one nautical mile per hour."}
  - {q: "Which side of a ship is port?", a: "Port is the left side, facing the bow."}
