# Structure of one SMACH container, as smach_ros publishes it: its children and
# the transitions between them. Sent on every change and periodically.
std_msgs/Header header
string path              # container path, "/"-separated from the root
string[] children        # child labels
string[] internal_outcomes  # transition i: from outcomes_from[i] with outcome internal_outcomes[i] to outcomes_to[i]
string[] outcomes_from
string[] outcomes_to
string[] container_outcomes
