# Run-time status of one SMACH container.
std_msgs/Header header
string path
string[] initial_states
string[] active_states
string local_data        # the container's userdata as a JSON object (non-JSON values as repr strings)
string info              # free text, e.g. the last transition
