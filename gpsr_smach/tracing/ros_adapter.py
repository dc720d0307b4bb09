"""ROS messages as plain Python for the recorder (no ROS import needed here).

A ROS 2 Python message lists its fields through `get_fields_and_field_types()`;
`message_to_dict` walks that, so action goals, feedback and results can be
handed to the recorder as dicts. `image_from_msg` reads a
sensor_msgs/Image-like object (height, width, encoding, step, data) into a
numpy array for `record_camera_frame`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

#: Long arrays in goals/results (point lists, image data) are cut to this many items.
MAX_ARRAY_ITEMS = 32

_CHANNELS = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1, "8UC1": 1, "8UC3": 3}


def message_to_dict(msg: Any, max_items: int = MAX_ARRAY_ITEMS) -> Any:
    """A ROS message (or anything nested in one) as dicts, lists and scalars."""
    fields = getattr(msg, "get_fields_and_field_types", None)
    if callable(fields):
        return {name: message_to_dict(getattr(msg, name), max_items) for name in fields()}
    if isinstance(msg, bytes | bytearray | memoryview):
        return f"<{len(msg)} bytes>"
    if isinstance(msg, str | int | float | bool) or msg is None:
        return msg
    if isinstance(msg, np.ndarray):
        msg = msg.tolist()
    if hasattr(msg, "__len__") and hasattr(msg, "__iter__"):
        items = list(msg)
        out = [message_to_dict(v, max_items) for v in items[:max_items]]
        if len(items) > max_items:
            out.append(f"... {len(items) - max_items} more")
        return out
    return str(msg)


def image_from_msg(msg: Any) -> tuple[np.ndarray, str]:
    """The pixels of a sensor_msgs/Image-like message and its encoding (rgb8, bgr8, mono8 ...)."""
    encoding = str(msg.encoding)
    channels = _CHANNELS.get(encoding)
    if channels is None:
        raise ValueError(f"unsupported image encoding {encoding!r}")
    height, width = int(msg.height), int(msg.width)
    step = int(getattr(msg, "step", 0) or width * channels)
    raw = np.frombuffer(bytes(msg.data), dtype=np.uint8)
    rows = raw[: height * step].reshape(height, step)[:, : width * channels]
    array = rows.reshape(height, width, channels) if channels > 1 else rows.reshape(height, width)
    return array, encoding
