"""What the robot does between two attempts of a perception or a listen, as states: the
recoveries (`states.attempts.Recovery`) of the compiled plan's `AttemptBudget` containers,
one module per kind of call (objects, people, listens, guides). Each step is a state of the
budget's container, so introspection and the trace show every viewpoint the robot tried; a
count's other views are states of its own machine (`recovery.counting`).
"""

from gpsr_smach.recovery.guiding import ComeAlongAgain
from gpsr_smach.recovery.listen import AskAgain
from gpsr_smach.recovery.objects import (
    SEARCH_KEY,
    ObjectSearch,
    ObjectViewpoints,
    is_free_spot,
    lateral_steps,
    other_sides,
    placements_to_search,
    search_of,
)
from gpsr_smach.recovery.people import PersonViewpoints, search_budget

__all__ = ["SEARCH_KEY", "AskAgain", "ComeAlongAgain", "ObjectSearch", "ObjectViewpoints", "PersonViewpoints",
           "is_free_spot", "lateral_steps", "other_sides", "placements_to_search", "search_budget", "search_of"]
