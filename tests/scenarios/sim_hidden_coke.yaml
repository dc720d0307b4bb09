# The coke is hidden behind a box from the kitchen table's stand pose: perception finds it only
# from another viewpoint (the thesis's lateral move / turning the head).
name: sim_hidden_coke
arena: leipzig_2016
seed: 2
staging:
  robot: kitchen_table
  objects: {coke: kitchen_table}
faults:
  object_hidden: [coke]
