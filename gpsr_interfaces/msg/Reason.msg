# The fixed set of reason codes every skill result uses in its `reason` field.
# A result with success=true carries OK; every failure carries exactly one of
# the other codes. Executors branch on the code, people read `message`.
string OK=OK                    # the skill did what was asked
string NOT_FOUND=NOT_FOUND      # nothing matching was seen / the named place or thing is unknown to the robot
string UNREACHABLE=UNREACHABLE  # no path exists to the goal, or it lies outside the map
string BLOCKED=BLOCKED          # a path existed but an obstacle stopped the robot on it
string NOT_HOLDING=NOT_HOLDING  # release or handover asked while the gripper holds nothing (or something else)
string OUT_OF_REACH=OUT_OF_REACH  # the arm cannot reach the target from where the base stands
string SLIPPED=SLIPPED          # the object was grasped but fell out of the gripper
string NO_SPEECH=NO_SPEECH      # listen heard nothing before its timeout
string NOT_UNDERSTOOD=NOT_UNDERSTOOD  # listen heard words that made no sense where an answer was expected
string CANCELLED=CANCELLED      # the goal was cancelled by the client
string TIMEOUT=TIMEOUT          # the skill ran out of its time budget (sim time)
string INVALID_GOAL=INVALID_GOAL  # the goal is malformed or names something of the wrong kind
string INTERNAL=INTERNAL        # the server failed for a reason of its own
string BUSY=BUSY                # the server (or executor) already runs a goal and rejects this one
string PERSON_LAGGING=PERSON_LAGGING  # a guided person fell too far behind the robot (they still walk)
string PERSON_STOPPED=PERSON_STOPPED  # a guided person stopped walking and stays behind
string PLAN_STOPPED=PLAN_STOPPED  # never sent by a skill: a task of a plan that never ran because the plan stopped before it

# The code itself, when a reason is sent on its own.
string code
