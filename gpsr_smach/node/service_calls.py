"""A service call sent again when its answer is lost (the demo, the evaluation, the test clients)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


def call_again(client: Any, request: Any, wait: Callable[[Any, float], Any], each: float,
               tries: int = 3) -> Any:
    """Call, and send the request again when no answer comes within ``each`` seconds (``wait``
    raises TimeoutError): just after discovery, Fast DDS can drop the server's response before
    it has matched this client's reader. Only for calls that may be repeated (reading the
    truth; a staging puts the same things in the same places; forgetting twice forgets)."""
    for attempt in range(1, tries + 1):
        future = client.call_async(request)
        try:
            return wait(future, each)
        except TimeoutError:
            client.remove_pending_request(future)
            if attempt == tries:
                raise
    raise AssertionError("unreachable")
