# Once in the living room, the robot's localisation believes it is still in the corridor
# (the thesis's failure story in large rooms): /gpsr/robot/pose and navigate's results say
# corridor while ground truth says living room.
name: sim_lost_in_living_room
arena: leipzig_2016
seed: 6
staging:
  robot: corridor
faults:
  localisation_drift: {in_room: living_room, believes_room: corridor}
