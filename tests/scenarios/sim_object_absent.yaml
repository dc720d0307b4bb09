# The pringles are not where the arena says (not in the scene at all).
name: sim_object_absent
arena: leipzig_2016
seed: 9
staging:
  robot: bedside
faults:
  object_absent: [pringles]
