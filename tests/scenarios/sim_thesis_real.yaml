# The real robot's per-attempt success rates (thesis table 5-14) and the first grasp forced to
# fail, for retry behaviour.
name: sim_thesis_real
arena: leipzig_2016
seed: 8
profile: thesis_real
staging:
  robot: waiting_pose
faults:
  fail_attempts: {grasp_object: [1]}
