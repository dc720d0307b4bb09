"""Evaluation: the thesis's table 5-14 reproduced in simulation, with recovery on and off.

``scripts/evaluate`` generates commands (``interpretation.generate``), stages the
simulator's world from each command's ground truth, runs the command end to end
through ``/gpsr/execute_command`` on parallel workers (each with its own ROS
domain, simulator and executor), and writes per-skill attempt counts in the
layout of table 5-14, task and command success rates, failure reasons, a CSV
row per command, a markdown report and PNG charts.

Modules: ``config`` (settings, command line), ``jobs`` (generated commands),
``staging`` (Stage requests from ground truth), ``ros_worker`` (one worker's
nodes and its action client), ``fake`` (a ROS-free stand-in), ``runner``
(workers and progress), ``records`` and ``metrics`` (figures), ``csv_out``,
``report``, ``charts`` and ``outputs`` (files), ``cli`` (the entry point).
"""
