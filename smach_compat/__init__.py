"""SMACH-compatible hierarchical state machines.

This package stands where the ``smach`` dependency would: it offers smach's
public API and behaviour (states, userdata with remapping, StateMachine,
Concurrence, Sequence, Iterator) and imports nothing of the project and no
ROS. Everything else imports it one way only::

    import smach_compat as smach

With ``GPSR_SMACH_BACKEND=upstream`` the installed upstream ``smach`` is
handed out instead, so the same machines run on it.
"""
