"""The spoken dialogue: the GPSR session machine, its settings, and the Open Challenge's
answers, plan explanations and belief checks. Plain Python over the world model; the node
(`gpsr_smach.node.session_ros`) gives it a robot made of ROS skills.
"""
