"""The ROS side of the executor: its node and services, the session's ROS robot, the DDS
environment every harness starts nodes in, and the child processes those harnesses run.

The plan core (`gpsr_smach`'s own modules) never imports this package, so it compiles and
runs plans without ROS.
"""
