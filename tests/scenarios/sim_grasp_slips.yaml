# The coke slips out of the gripper two sim seconds after it is grasped (a low battery in the
# thesis's story), so it falls on the way and the release finds the gripper empty.
name: sim_grasp_slips
arena: leipzig_2016
seed: 4
staging:
  robot: kitchen_table
  objects: {coke: kitchen_table}
faults:
  grasp_slips:
    - {object: coke, after: 2.0}
