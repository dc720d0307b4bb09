# Navigation blocked (thesis 4.2.2): a box the robot's map does not know stands in the
# kitchen door and the dining arch. The task that needs the kitchen fails after its attempts,
# the robot says why (blocked the first time; then, knowing both boxes, it finds no way), the
# plan goes on, and the handover is skipped (nobody was found).
name: exec_blocked_path
arena: leipzig_2016
seed: 3
profile: ideal
staging:
  robot: corridor
  objects: {coke: desk}
faults:
  path_blocked:
    - at: kitchen_door
      size: [0.8, 0.5, 0.8]
    - at: dining_arch
      size: [0.8, 0.5, 0.8]
executor: {attempts: 2}
commands:
  - text: find a person in the kitchen and say your name
    expect:
      outcome: failed
      tasks: [failed, succeeded]
      reasons: [BLOCKED]
      robot_says: [i could not get to the kitchen because the way is blocked]
  - text: grasp the coke from the desk and deliver it to anna in the kitchen
    keep_beliefs: true
    expect:
      outcome: failed
      tasks: [succeeded, succeeded, failed, skipped]
      reasons: [null, null, UNREACHABLE]
      robot_says: [i could not get to the kitchen because i found no way there, because i did not find the person]
