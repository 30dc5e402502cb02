"""The view choices saved with a project, typed: :class:`ViewState`.

Each field is what one pane shows and how (the curve editor's grid, the timeline's onion
skin and compare view, the spectrum's scale …). The Document holds one frozen ViewState;
``Document.set_view(**fields)`` replaces it and emits ``view_changed(name)`` once for each
field whose value really changed, so a pane redraws only for what concerns it.

Project files keep the view as a plain JSON object (:meth:`ViewState.to_dict`); reading
one back (:meth:`ViewState.from_dict`) is tolerant, because a view choice is never worth
refusing a file for: unknown keys are ignored and a value of the wrong type or out of
range falls back to the field's default. Setting a field from code is strict
(:meth:`ViewState.replace` raises ``ValueError``), so a pane's mistake shows in tests.

Transient state — the filter preview the spectrum shows while its Filters tab is open —
is not here: it lives on the Document (``filter_preview``) and is never saved.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

from fdstudio.core.modes import MODES

__all__ = ["ViewState", "SPECTRUM_RANGES", "DEFAULT_ONION", "MAX_ONION", "FPS_RANGE",
           "MAX_COMPARE_FRAMES"]

#: The spectrum's quick k ranges (half-widths); "all" shows every frequency.
SPECTRUM_RANGES = ("4", "16", "64", "all")
#: Frames drawn before and after the current one by default, and at most.
DEFAULT_ONION = 2
MAX_ONION = 30
#: Playback speeds offered (frames per second).
FPS_RANGE = (0.5, 120.0)
#: Largest Q of the compare view's own sequence (0 means the document's Q).
MAX_COMPARE_FRAMES = 100_000

CurveRange = tuple[tuple[float, float], tuple[float, float]]


@dataclass(frozen=True)
class ViewState:
    """The saved view choices of every pane (see the module docstring).

    Curve editor: ``grid``, ``ghost`` (the other shape drawn faintly), ``curve_range``
    (the visible ((x0, x1), (y0, y1)), None: fit the shapes). Timeline: ``fps``,
    ``loop``, ``pingpong``, ``onion`` (frames drawn before and after the current one),
    ``compare`` (the compare view shown), ``compare_mode`` (None: the default partner of
    the document's mode), ``compare_frames`` (0: the document's Q). Spectrum:
    ``spectrum_log``, ``spectrum_degrees``, ``spectrum_show_c0``, ``spectrum_ghost``,
    ``spectrum_range`` (one of :data:`SPECTRUM_RANGES`).
    """

    grid: bool = False
    ghost: bool = True
    curve_range: CurveRange | None = None
    fps: float = 12.0
    loop: bool = True
    pingpong: bool = False
    onion: int = DEFAULT_ONION
    compare: bool = False
    compare_mode: str | None = None
    compare_frames: int = 0
    spectrum_log: bool = False
    spectrum_degrees: bool = True
    spectrum_show_c0: bool = True
    spectrum_ghost: bool = False
    spectrum_range: str = "16"

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The field names, in order."""
        return tuple(f.name for f in fields(cls))

    def replace(self, **changes: Any) -> ViewState:
        """A copy with ``changes``; ``ValueError`` for an unknown field or a bad value."""
        unknown = set(changes) - set(self.names())
        if unknown:
            raise ValueError(f"unknown view field(s): {', '.join(sorted(unknown))}; "
                             f"the fields are {', '.join(self.names())}")
        return replace(self, **{k: _check(k, v) for k, v in changes.items()})

    def changed_fields(self, other: ViewState) -> tuple[str, ...]:
        """The names of the fields whose values differ in ``other``, in field order."""
        return tuple(n for n in self.names() if getattr(self, n) != getattr(other, n))

    # -- files --------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """A plain JSON-ready dict of every field (tuples as lists)."""
        d = asdict(self)
        if self.curve_range is not None:
            d["curve_range"] = [list(self.curve_range[0]), list(self.curve_range[1])]
        return d

    @classmethod
    def from_dict(cls, data: Any) -> ViewState:
        """The view stored in a project file, tolerantly: unknown keys are ignored and a
        value that is of the wrong type or out of range keeps the field's default (so is
        anything that is not a dict at all)."""
        if not isinstance(data, dict):
            return cls()
        kw: dict[str, Any] = {}
        for name in cls.names():
            if name in data:
                try:
                    kw[name] = _check(name, data[name])
                except ValueError:
                    continue
        return cls(**kw)


# -- checking one value -------------------------------------------------------------------
def _bool(value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"must be true or false, not {value!r}")
    return value


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"must be a number, not {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"must be finite, not {value!r}")
    return x


def _int_in(lo: int, hi: int) -> Callable[[Any], int]:
    def check(value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"must be a whole number, not {value!r}")
        if not lo <= value <= hi:
            raise ValueError(f"must be from {lo} to {hi}, not {value}")
        return int(value)
    return check


def _fps(value: Any) -> float:
    x = _number(value)
    lo, hi = FPS_RANGE
    if not lo <= x <= hi:
        raise ValueError(f"must be from {lo:g} to {hi:g} frames per second, not {x:g}")
    return x


def _compare_mode(value: Any) -> str | None:
    if value is None or value == "":
        return None
    if value not in MODES:
        raise ValueError(f"must be one of {', '.join(MODES)}, not {value!r}")
    return str(value)


def _spectrum_range(value: Any) -> str:
    text = str(value) if isinstance(value, int | str) and not isinstance(value, bool) else ""
    if text not in SPECTRUM_RANGES:
        raise ValueError(f"must be one of {', '.join(SPECTRUM_RANGES)}, not {value!r}")
    return text


def _curve_range(value: Any) -> CurveRange | None:
    if value is None:
        return None
    try:
        (x0, x1), (y0, y1) = value
    except (TypeError, ValueError):
        raise ValueError(f"must be [[x0, x1], [y0, y1]], not {value!r}") from None
    x0, x1, y0, y1 = (_number(v) for v in (x0, x1, y0, y1))
    if not (x1 > x0 and y1 > y0):
        raise ValueError("must have x1 > x0 and y1 > y0")
    return ((x0, x1), (y0, y1))


_CHECKS: dict[str, Callable[[Any], Any]] = {
    "grid": _bool,
    "ghost": _bool,
    "curve_range": _curve_range,
    "fps": _fps,
    "loop": _bool,
    "pingpong": _bool,
    "onion": _int_in(0, MAX_ONION),
    "compare": _bool,
    "compare_mode": _compare_mode,
    "compare_frames": _int_in(0, MAX_COMPARE_FRAMES),
    "spectrum_log": _bool,
    "spectrum_degrees": _bool,
    "spectrum_show_c0": _bool,
    "spectrum_ghost": _bool,
    "spectrum_range": _spectrum_range,
}


def _check(name: str, value: Any) -> Any:
    try:
        return _CHECKS[name](value)
    except ValueError as exc:
        raise ValueError(f"view field {name} {exc}") from None
