# The robot's pose as its localisation believes it (it may drift from the truth).
builtin_interfaces/Time stamp
float64 x                # map frame, metres
float64 y
float64 yaw              # radians
string room              # the room the robot believes it is in ("" outside the map)
