# Simulation truth of one thing (tests and tools only; never used by the executor).
string name
string kind              # "object" | "person" | "robot" | "operator"
float64 x
float64 y
float64 z
float64 yaw
string room              # room it is in ("" outside)
string location          # placement it stands on ("" if none)
string held_by           # "robot", a person's name, or ""
string hand              # an object the robot holds: the hand holding it, "left" | "right"; else ""
string held_left         # the robot: what its left hand holds ("" if nothing); others ""
string held_right        # the robot: what its right hand holds ("" if nothing); others ""
string posture           # a person: what their body shows, "standing" | "sitting" | "lying"; others ""
string gesture           # a person: the gesture their arms show ("waving"), "" for none; others ""
string clothes           # a person: "red jacket", "" for none; others ""
