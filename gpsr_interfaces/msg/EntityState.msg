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
