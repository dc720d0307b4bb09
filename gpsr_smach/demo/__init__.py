"""The demo (``scripts/demo``, ``python -m gpsr_smach.demo``): a GPSR session in simulation,
printed as a dialogue. `steps` is what the scripted operator says and the world each sentence
needs, `printing` how the dialogue is shown, `run` the processes and the ROS node that drive it.
"""
