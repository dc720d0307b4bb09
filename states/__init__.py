"""Leaf states: one module per robot skill, each a ROS 2 action client state."""
