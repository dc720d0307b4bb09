# A box the robot's map does not know stands in the kitchen door: the first navigation into the
# kitchen stops with BLOCKED; the robot then knows the box and the next plan is UNREACHABLE
# unless another way exists (here: through the living room and the dining arch).
name: sim_blocked_kitchen_door
arena: leipzig_2016
seed: 3
staging:
  robot: corridor
faults:
  path_blocked:
    - at: kitchen_door
      size: [0.8, 0.5, 0.8]
