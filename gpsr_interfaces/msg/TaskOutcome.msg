# How one task of a command ended.
int32 step
string action_type
string outcome           # "succeeded" | "failed" | "skipped" | "cancelled"
string reason            # a Reason code of the skill that decided it ("" when succeeded)
string message           # for people
