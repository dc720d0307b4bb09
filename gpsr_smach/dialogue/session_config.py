"""The parameters of the spoken dialogue and of the executor node's session mode.

Plain dataclasses in a module of their own (no ROS, no interpreter), so the executor node
takes its parameter defaults from them without loading the dialogue.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class SessionConfig:
    """Parameters of the dialogue (all bounded)."""

    wait_for_door: bool = False
    go_to_waiting_pose: bool = True
    return_to_operator: bool = True  # back to the waiting pose after each command and check
    confirm: bool = True            # False: batch runs execute without asking (a reading not sure still asks)
    attempts: int = 3               # tries to understand one command (gpsr_2016_rules)
    max_silences: int = 3           # silent listens in a row that end the session (0: never)
    max_turns: int = 60             # listens in all, a hard bound on the session (0: none)
    confirm_tries: int = 3          # unclear answers to "is that right?" before dropping the command
    listen_timeout: float = 20.0    # sim seconds per listen


@dataclass
class SessionModeConfig:
    """The executor node's session-mode parameters."""

    session: SessionConfig = field(default_factory=SessionConfig)
    start_wait: float = 60.0      # wall seconds for the skill servers and the first /clock
    busy_wait: float = 120.0      # wall seconds a spoken command waits for a running goal
    summary_path: str = ""        # write the demo summary here when the session ends
    stop_wait: float = 8.0        # wall seconds the session gets to stop on shutdown
