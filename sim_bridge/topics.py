"""The speech topics the simulator publishes, and their QoS (no pybullet: clients import it).

Both keep their recent history for late joiners (transient local): a subscriber's reader
is matched by the simulator's writer a moment after the subscriber itself sees the
writer, and a sentence said in between — the first "where is the soup?" of a command sent
at once — would otherwise be lost to it. Subscribers that want the history ask for the
same QoS (`speech_qos`); a volatile subscriber still matches and gets only what comes.
"""

from __future__ import annotations

from typing import Any

ROBOT_SPEECH_TOPIC = "/gpsr/speech/robot"
OPERATOR_SPEECH_TOPIC = "/gpsr/speech/operator"
#: Sentences kept for a late joiner, per topic.
SPEECH_HISTORY = 50


def speech_qos() -> Any:
    """The speech topics' QoS, for the simulator's publishers and subscribers that join late."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=SPEECH_HISTORY, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      reliability=ReliabilityPolicy.RELIABLE)
