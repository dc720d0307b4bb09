# One high-level task of an interpreted command, the thesis's
# (task (plan user_speech) (action_type get_object) (params coke kitchen_table) (step 2)).
string plan              # "user_speech"
string action_type       # e.g. "get_object"
string[] params          # lower case, underscores
int32 step               # 1-based position in the task list
