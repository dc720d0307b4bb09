"""The pybullet home and robot, one ROS 2 action server per skill, faults, and the scripted operator."""
