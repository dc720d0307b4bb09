"""Userdata: the data a machine's states share, and the views states get.

A container owns a :class:`UserData` bag; each child runs on a
:class:`Remapper` over it that exposes only the child's declared keys,
renamed through the child's ``remapping``. Input-only values come back
read-only (:class:`Const`) where that can be enforced cheaply.
"""

from __future__ import annotations

import operator
from collections.abc import Iterable, Iterator, Mapping
from typing import Any

from .exceptions import InvalidUserCodeError

__all__ = ["UserData", "Remapper", "Const", "UserDataKeyError"]


class UserDataKeyError(KeyError, AttributeError):
    """A declared key is absent from the userdata.

    A ``KeyError`` as in smach, and also an ``AttributeError`` so that
    ``getattr(ud, key, default)`` and ``hasattr`` behave as Python expects.
    """

    def __str__(self) -> str:  # KeyError's str() would quote the whole message
        return str(self.args[0]) if self.args else ""


def _is_dunder(name: str) -> bool:
    # Protocol look-ups (copy, pickle, IPython) must see a plain AttributeError.
    return name[:2] == "__" and name[-2:] == "__"


class UserData:
    """An attribute bag: ``ud.x = 1``, ``ud.x``, ``'x' in ud``, ``ud.keys()``."""

    __slots__ = ("_data",)

    def __init__(self) -> None:
        object.__setattr__(self, "_data", {})

    def __getattr__(self, name: str) -> Any:
        if _is_dunder(name):
            raise AttributeError(name)
        try:
            return self._data[name]
        except KeyError:
            raise UserDataKeyError(f"SMACH userdata does not contain key '{name}'") from None

    def __setattr__(self, name: str, value: Any) -> None:
        self._data[name] = value

    def __delattr__(self, name: str) -> None:
        try:
            del self._data[name]
        except KeyError:
            raise UserDataKeyError(f"SMACH userdata does not contain key '{name}'") from None

    def __getitem__(self, key: str) -> Any:
        try:
            return self._data[key]
        except KeyError:
            raise UserDataKeyError(f"SMACH userdata does not contain key '{key}'") from None

    def __setitem__(self, key: str, value: Any) -> None:
        self._data[key] = value

    def __contains__(self, key: object) -> bool:
        return key in self._data

    def keys(self) -> list[str]:
        return list(self._data)

    def update(self, other: Any) -> None:
        """Copy every key of ``other`` (UserData, Remapper or mapping) into this bag."""
        if other is None:
            return
        for key in list(other.keys()):
            self._data[key] = other[key]

    def extract(self, keys: Iterable[str], remapping: Mapping[str, str]) -> UserData:
        """A new bag with ``keys`` read from this one through ``remapping``."""
        ud = UserData()
        for key in keys:
            ud[key] = self[remapping.get(key, key)]
        return ud

    def merge(self, ud: Any, keys: Iterable[str], remapping: Mapping[str, str]) -> None:
        """Write ``keys`` of ``ud`` into this bag, renamed through ``remapping``."""
        for key in keys:
            self._data[remapping.get(key, key)] = ud[key]

    def __getstate__(self) -> dict[str, Any]:
        return self._data

    def __setstate__(self, state: dict[str, Any]) -> None:
        object.__setattr__(self, "_data", dict(state))

    def __repr__(self) -> str:
        return f"UserData({self._data!r})"


# Values handed out unguarded from input-only keys: immutable scalars, and the
# builtin containers smach leaves mutable (upstream behaviour).
_UNGUARDED: frozenset[type] = frozenset(
    {str, int, float, bool, complex, bytes, type(None), tuple, frozenset, list, dict, set,
     bytearray, range}
)


def _guard(value: Any, key: str, label: str | None) -> Any:
    if type(value) in _UNGUARDED or isinstance(value, Const) or callable(value):
        return value
    return Const(value, key, label)


class Const:
    """A read-only view of an input-only userdata value.

    Reading attributes works (nested objects come back guarded too);
    assigning or deleting an attribute raises :class:`InvalidUserCodeError`
    (**fix**: upstream's guard silently drops the write). ``isinstance``
    sees the wrapped object's class.
    """

    __slots__ = ("_const_obj", "_const_key", "_const_label")

    def __init__(self, obj: Any, key: str = "?", label: str | None = None) -> None:
        object.__setattr__(self, "_const_obj", obj)
        object.__setattr__(self, "_const_key", key)
        object.__setattr__(self, "_const_label", label)

    @property  # type: ignore[misc]
    def __class__(self) -> type:  # noqa: F811 - makes isinstance() see the wrapped type
        return type(object.__getattribute__(self, "_const_obj"))

    def __getattr__(self, name: str) -> Any:
        return _guard(getattr(self._const_obj, name), self._const_key, self._const_label)

    def __setattr__(self, name: str, value: Any) -> None:
        raise InvalidUserCodeError(
            f"State '{self._const_label or '?'}' tried to set attribute '{name}' of userdata "
            f"key '{self._const_key}', which it declared input-only; declare it as an "
            "output or io key to change it"
        )

    def __delattr__(self, name: str) -> None:
        self.__setattr__(name, None)

    def __repr__(self) -> str:
        return repr(self._const_obj)

    def __str__(self) -> str:
        return str(self._const_obj)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Const):
            other = object.__getattribute__(other, "_const_obj")
        return bool(self._const_obj == other)

    def __hash__(self) -> int:
        return hash(self._const_obj)

    def __bool__(self) -> bool:
        return bool(self._const_obj)

    def __len__(self) -> int:
        return len(self._const_obj)

    def __iter__(self) -> Iterator[Any]:
        return iter(self._const_obj)

    def __contains__(self, item: object) -> bool:
        return item in self._const_obj

    def __getitem__(self, item: Any) -> Any:
        return _guard(self._const_obj[item], self._const_key, self._const_label)

    def __setitem__(self, item: Any, value: Any) -> None:
        raise InvalidUserCodeError(
            f"State '{self._const_label or '?'}' tried to set an item of userdata key "
            f"'{self._const_key}', which it declared input-only"
        )

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self._const_obj(*args, **kwargs)


def _delegate_operator(name: str) -> None:
    op = getattr(operator, name.strip("_"), None)
    if op is None:
        return

    def method(self: Const, *args: Any) -> Any:
        return op(object.__getattribute__(self, "_const_obj"), *args)

    method.__name__ = name
    setattr(Const, name, method)


# Arithmetic and comparisons read the wrapped value (numbers-like objects,
# arrays); none of them can assign an attribute of it.
for _name in (
    "__lt__", "__le__", "__gt__", "__ge__", "__ne__", "__add__", "__sub__", "__mul__",
    "__truediv__", "__floordiv__", "__mod__", "__pow__", "__neg__", "__pos__", "__abs__",
    "__matmul__", "__and__", "__or__", "__xor__", "__invert__", "__index__",
):
    _delegate_operator(_name)
Const.__float__ = lambda self: float(object.__getattribute__(self, "_const_obj"))  # type: ignore[attr-defined]
Const.__int__ = lambda self: int(object.__getattribute__(self, "_const_obj"))  # type: ignore[attr-defined]


class Remapper:
    """A state's view of its parent's userdata.

    It shows only the declared keys, each renamed through ``remapping``
    (``{child_key: parent_key}``). Reading an undeclared key, or writing one
    not declared as output (**fix**: upstream drops such a write), raises
    :class:`InvalidUserCodeError` naming the key and the state.
    """

    __slots__ = ("_ud", "_store", "_in", "_out", "_readonly", "_label")
    _ud: Any
    _store: Any  # the parent bag's dict, or anything with items
    _in: dict[str, str]  # child key -> parent key, for input keys
    _out: dict[str, str]  # child key -> parent key, for output keys
    _readonly: frozenset[str]
    _label: str | None

    def __init__(
        self,
        ud: Any,
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
        remapping: Mapping[str, str] | None = None,
        state_label: str | None = None,
    ) -> None:
        remap = dict(remapping or {})
        inputs = {key: remap.get(key, key) for key in input_keys}
        outputs = {key: remap.get(key, key) for key in output_keys}
        set_ = object.__setattr__
        set_(self, "_ud", ud)
        # Read the parent bag's dict directly when we can: it is the hot path.
        set_(self, "_store", ud._data if type(ud) is UserData else ud)
        set_(self, "_in", inputs)
        set_(self, "_out", outputs)
        set_(self, "_readonly", frozenset(k for k in inputs if k not in outputs))
        set_(self, "_label", state_label)

    def _undeclared(self, key: str, how: str, declared: Iterable[str]) -> InvalidUserCodeError:
        return InvalidUserCodeError(
            f"State '{self._label or '?'}' {how} userdata key '{key}', which it did not "
            f"declare as {'an input' if how == 'read' else 'an output'} key "
            f"(declared: {sorted(declared)})"
        )

    def _read(self, key: str) -> Any:
        parent_key = self._in.get(key)
        if parent_key is None:
            if _is_dunder(key):
                raise AttributeError(key)
            raise self._undeclared(key, "read", self._in)
        try:
            value = self._store[parent_key]
        except KeyError:
            raise UserDataKeyError(
                f"State '{self._label or '?'}' read userdata key '{key}'"
                + (f" (remapped to '{parent_key}')" if parent_key != key else "")
                + ", which is not set"
            ) from None
        if key in self._readonly:
            return _guard(value, key, self._label)
        return value

    def _write(self, key: str, value: Any) -> None:
        parent_key = self._out.get(key)
        if parent_key is None:
            raise self._undeclared(key, "wrote", self._out)
        self._store[parent_key] = value

    __getattr__ = _read
    __getitem__ = _read
    __setattr__ = _write
    __setitem__ = _write

    def __contains__(self, key: object) -> bool:
        if not isinstance(key, str):
            return False
        parent_key = self._in.get(key) or self._out.get(key)
        return parent_key is not None and parent_key in self._store

    def keys(self) -> list[str]:
        """The declared keys (child names) that are set in the parent's data."""
        names = dict.fromkeys([*self._in, *self._out])
        return [key for key in names if key in self]

    def get_registered_input_keys(self) -> tuple[str, ...]:
        return tuple(self._in)

    def get_registered_output_keys(self) -> tuple[str, ...]:
        return tuple(self._out)

    def __repr__(self) -> str:
        return f"Remapper(in={self._in}, out={self._out}, state={self._label!r})"
