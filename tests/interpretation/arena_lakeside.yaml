# Test arena of the interpretation tests (not shipped): the Leipzig floor plan
# with entirely different rooms, furniture, objects, names and aliases.
name: lakeside
description: 'Test arena of the interpretation tests: the Leipzig floor plan with entirely different rooms,
  furniture, objects, names and aliases, so nothing the interpreter understands can come from code.'
rooms:
  workshop:
    outline:
    - - 0.0
      - 0.0
    - - 3.5
      - 0.0
    - - 3.5
      - 3.0
    - - 0.0
      - 3.0
    stand_pose:
    - 1.9
    - 1.6
    - 3.1416
  laundry:
    outline:
    - - 3.5
      - 0.0
    - - 5.5
      - 0.0
    - - 5.5
      - 3.0
    - - 3.5
      - 3.0
    stand_pose:
    - 4.5
    - 1.6
    - -1.5708
  nursery:
    outline:
    - - 5.5
      - 0.0
    - - 10.0
      - 0.0
    - - 10.0
      - 3.0
    - - 5.5
      - 3.0
    stand_pose:
    - 6.6
    - 1.8
    - 0.0
  gallery:
    outline:
    - - 0.0
      - 3.0
    - - 10.0
      - 3.0
    - - 10.0
      - 4.6
    - - 0.0
      - 4.6
    stand_pose:
    - 6.0
    - 3.8
    - 0.0
  scullery:
    outline:
    - - 0.0
      - 4.6
    - - 5.5
      - 4.6
    - - 5.5
      - 8.0
    - - 0.0
      - 8.0
    stand_pose:
    - 1.4
    - 5.4
    - 1.5708
  sun_lounge:
    outline:
    - - 5.5
      - 4.6
    - - 10.0
      - 4.6
    - - 10.0
      - 8.0
    - - 5.5
      - 8.0
    stand_pose:
    - 8.0
    - 6.0
    - 3.1416
doors:
  porch_door:
    between:
    - gallery
    - outside
    center:
    - 10.0
    - 3.8
    width: 1.0
    opens_at: 2.0
    entrance: true
  workshop_door:
    between:
    - gallery
    - workshop
    center:
    - 2.5
    - 3.0
    width: 0.9
  laundry_door:
    between:
    - gallery
    - laundry
    center:
    - 4.5
    - 3.0
    width: 0.9
  nursery_door:
    between:
    - gallery
    - nursery
    center:
    - 6.5
    - 3.0
    width: 0.9
  scullery_door:
    between:
    - gallery
    - scullery
    center:
    - 1.4
    - 4.6
    width: 0.9
  lounge_door:
    between:
    - gallery
    - sun_lounge
    center:
    - 8.5
    - 4.6
    width: 1.0
  garden_arch:
    between:
    - scullery
    - sun_lounge
    center:
    - 5.5
    - 6.6
    width: 0.9
robot:
  start:
  - 11.0
  - 3.8
  - 3.1416
  entrance_door: porch_door
  waiting_pose:
  - 8.5
  - 5.4
  - 1.5708
  radius: 0.3
operator:
  pose:
  - 8.5
  - 6.5
  - -1.5708
robot_facts:
  name: Rosie
  team: Lakeside Robotics
  country: Norway
locations:
  workbench:
    room: workshop
    center:
    - 1.2
    - 0.4
    size:
    - 1.4
    - 0.7
    height: 0.75
    stand_pose:
    - 1.2
    - 1.3
    - -1.5708
    placement: true
    beacon: true
    category: tools
  tool_chest:
    room: workshop
    center:
    - 0.3
    - 2.2
    size:
    - 0.5
    - 0.5
    height: 0.6
    stand_pose:
    - 1.0
    - 2.2
    - 3.1416
    placement: true
  crib:
    room: nursery
    center:
    - 8.95
    - 1.1
    size:
    - 2.0
    - 1.6
    height: 0.5
    stand_pose:
    - 7.3
    - 1.1
    - 0.0
    beacon: true
    manipulable: false
  changing_table:
    room: nursery
    center:
    - 9.6
    - 2.35
    size:
    - 0.6
    - 0.45
    height: 0.55
    stand_pose:
    - 8.75
    - 2.35
    - 0.0
    placement: true
    category: toys
  counter:
    room: scullery
    center:
    - 0.3
    - 5.6
    size:
    - 0.5
    - 1.2
    height: 1.0
    stand_pose:
    - 1.1
    - 5.6
    - 3.1416
    placement: true
  pantry_shelf:
    room: scullery
    center:
    - 0.8
    - 7.7
    size:
    - 1.0
    - 0.5
    height: 0.9
    stand_pose:
    - 0.8
    - 6.9
    - 1.5708
    placement: true
  wash_basin:
    room: scullery
    center:
    - 2.2
    - 7.65
    size:
    - 0.8
    - 0.6
    height: 0.9
    stand_pose:
    - 2.2
    - 6.8
    - 1.5708
    placement: true
    beacon: true
    category: tableware
  recycling_bin:
    room: scullery
    center:
    - 1.55
    - 7.75
    size:
    - 0.4
    - 0.35
    height: 0.5
    stand_pose:
    - 1.55
    - 6.9
    - 1.5708
    placement: true
    trash_bin: true
  spice_rack:
    room: scullery
    center:
    - 3.5
    - 7.75
    size:
    - 0.9
    - 0.4
    height: 0.8
    stand_pose:
    - 3.5
    - 7.0
    - 1.5708
    placement: true
    category: beverages
  fruit_bowl_stand:
    room: scullery
    center:
    - 4.8
    - 7.75
    size:
    - 0.8
    - 0.4
    height: 0.9
    stand_pose:
    - 4.8
    - 7.0
    - 1.5708
    placement: true
    category: fruits
  breakfast_bar:
    room: scullery
    center:
    - 2.6
    - 5.8
    size:
    - 1.2
    - 0.8
    height: 0.75
    stand_pose:
    - 2.6
    - 6.75
    - -1.5708
    placement: true
    beacon: true
  chopping_block:
    room: scullery
    center:
    - 4.4
    - 5.6
    size:
    - 1.0
    - 0.7
    height: 0.75
    stand_pose:
    - 4.4
    - 6.55
    - -1.5708
    placement: true
    beacon: true
  piano:
    room: sun_lounge
    center:
    - 7.2
    - 7.7
    size:
    - 1.2
    - 0.45
    height: 0.5
    stand_pose:
    - 7.2
    - 6.9
    - 1.5708
    placement: true
    beacon: true
  window_sill:
    room: sun_lounge
    center:
    - 9.75
    - 7.2
    size:
    - 0.4
    - 1.0
    height: 0.8
    stand_pose:
    - 9.0
    - 7.2
    - 0.0
    placement: true
    category: cleaning
  coffee_table:
    room: sun_lounge
    center:
    - 7.0
    - 5.8
    size:
    - 1.0
    - 0.6
    height: 0.45
    stand_pose:
    - 7.0
    - 6.65
    - -1.5708
    placement: true
    beacon: true
  console_table:
    room: gallery
    center:
    - 4.5
    - 4.35
    size:
    - 0.8
    - 0.4
    height: 0.8
    stand_pose:
    - 4.5
    - 3.6
    - 1.5708
    placement: true
    beacon: true
categories:
  tools:
    singular: tool
    default_location: workbench
  toys:
    singular: toy
    default_location: changing_table
  fruits:
    singular: fruit
    default_location: fruit_bowl_stand
  beverages:
    singular: beverage
    default_location: spice_rack
  cleaning:
    singular: cleaning supply
    plural: cleaning supplies
    default_location: window_sill
  tableware:
    default_location: wash_basin
objects:
  hammer:
    category: tools
    kind: known
    shape: box
    size:
    - 0.08
    - 0.08
    - 0.12
    start: workbench
    mass: 0.2
  screwdriver:
    category: tools
    kind: known
    shape: cylinder
    size:
    - 0.08
    - 0.08
    - 0.12
    start: workbench
    mass: 0.2
  tape_measure:
    category: tools
    kind: alike
    shape: box
    size:
    - 0.08
    - 0.08
    - 0.12
    start: workbench
    mass: 0.2
  teddy_bear:
    category: toys
    kind: known
    shape: box
    size:
    - 0.08
    - 0.08
    - 0.12
    start: changing_table
    mass: 0.2
  rubber_duck:
    category: toys
    kind: known
    shape: sphere
    size:
    - 0.08
    - 0.08
    - 0.12
    start: changing_table
    mass: 0.2
  building_blocks:
    category: toys
    kind: alike
    shape: box
    size:
    - 0.08
    - 0.08
    - 0.12
    start: changing_table
    mass: 0.2
  banana:
    category: fruits
    kind: alike
    shape: cylinder
    size:
    - 0.08
    - 0.08
    - 0.12
    start: fruit_bowl_stand
    mass: 0.2
  mango:
    category: fruits
    kind: known
    shape: sphere
    size:
    - 0.08
    - 0.08
    - 0.12
    start: fruit_bowl_stand
    mass: 0.2
  kiwi:
    category: fruits
    kind: known
    shape: sphere
    size:
    - 0.08
    - 0.08
    - 0.12
    start: fruit_bowl_stand
    mass: 0.2
  orange_juice:
    category: beverages
    kind: known
    shape: box
    size:
    - 0.08
    - 0.08
    - 0.12
    start: spice_rack
    mass: 0.2
  lemonade:
    category: beverages
    kind: known
    shape: cylinder
    size:
    - 0.08
    - 0.08
    - 0.12
    start: spice_rack
    mass: 0.2
  mineral_water:
    category: beverages
    kind: known
    shape: cylinder
    size:
    - 0.08
    - 0.08
    - 0.12
    start: spice_rack
    mass: 0.2
  detergent:
    category: cleaning
    kind: known
    shape: box
    size:
    - 0.08
    - 0.08
    - 0.12
    start: window_sill
    mass: 0.2
  scrub_brush:
    category: cleaning
    kind: alike
    shape: box
    size:
    - 0.08
    - 0.08
    - 0.12
    start: window_sill
    mass: 0.2
  mug:
    category: tableware
    kind: known
    shape: cylinder
    size:
    - 0.08
    - 0.08
    - 0.12
    start: wash_basin
    mass: 0.2
  saucer:
    category: tableware
    kind: known
    shape: cylinder
    size:
    - 0.08
    - 0.08
    - 0.12
    start: wash_basin
    mass: 0.2
people:
  oliver:
    gender: male
    room: scullery
    pose:
    - 5.1
    - 4.95
    - 3.1416
    clothes:
      colour: black
      garment: jacket
  grace:
    gender: female
    room: workshop
    pose:
    - 3.0
    - 0.8
    - 3.1416
    posture: sitting
    clothes:
      colour: orange
      garment: t shirt
  hugo:
    gender: male
    room: nursery
    pose:
    - 6.0
    - 0.6
    - 0.0
  ingrid:
    gender: female
    room: sun_lounge
    pose:
    - 6.0
    - 5.0
    - 0.0
    gesture: waving
    clothes:
      colour: white
      garment: blouse
  kenji:
    gender: male
    room: laundry
    pose:
    - 4.5
    - 0.6
    - 1.5708
    gesture: pointing_left
  lucia:
    gender: female
    room: sun_lounge
    pose:
    - 9.5
    - 5.1
    - 3.1416
    posture: sitting
    gesture: raising left arm
    clothes:
      colour: blue
      garment: sweater
  mary_ann:
    gender: female
    room: workshop
    pose:
    - 3.0
    - 2.0
    - 3.1416
    present: false
  pedro:
    gender: male
    room: scullery
    pose:
    - 3.55
    - 4.95
    - 1.5708
    present: false
  zoe:
    gender: female
    room: sun_lounge
    pose:
    - 9.5
    - 5.1
    - 3.1416
    present: false
    gesture: pointing right
    clothes:
      colour: red
      garment: coat
  tobias:
    gender: male
    room: nursery
    pose:
    - 6.0
    - 1.6
    - 0.0
    present: false
    posture: lying
aliases:
  work shop: workshop
  laundry room: laundry
  kids room: nursery
  sunroom: sun_lounge
  bench: workbench
  coffee mug: mug
  oj: orange_juice
  teddy: teddy_bear
  maryann: mary_ann
  recycling: recycling_bin
questions:
- q: What is the capital of Norway?
  a: Oslo
- q: How many legs does a spider have?
  a: Eight
