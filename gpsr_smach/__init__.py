"""The GPSR executor. Its own modules are the plan core (compile a task list into a SMACH
plan, run it, recover, phrase what the robot says; no ROS needed); its subpackages are the
rooms beside it: `node` (the ROS node and services), `dialogue`, `demo`, `introspection`,
`tracing` and `evaluation`."""
