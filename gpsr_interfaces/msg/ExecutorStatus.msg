# What the executor is doing now; published on every state change.
builtin_interfaces/Time stamp
string mode              # "command" (execute_command action) or "session" (dialogue loop)
string state             # "idle" | "interpreting" | "confirming" | "executing" | "paused"
string text              # the command being run ("" when idle)
string active_path       # active state path in the plan machine, e.g. "PLAN/STEP_2_GET_OBJECT/FIND_OBJECT"
int32 step               # active task step (0 when none)
string action_type       # active task's action_type
