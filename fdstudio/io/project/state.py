"""The whole of a document as one typed value: what a project file holds.

:class:`DocumentState` is frozen: the animation (:class:`fdstudio.core.keys.Keyframes`:
keys, segments, loop and the paper's-rules flag ``as_drawn``), the key being edited and
which end of its segment it is, the frame, the selected frequency, the view and, for an
autosave, the file it was made from. ``Document.state()`` returns one, ``load_state``
takes one, the project reader (:func:`fdstudio.io.project.state_from_json`) builds one
from any version of the file and the writer saves one as the current version. It lives in
``io`` (not ``model``) because the reader builds it and ``io`` sits below ``model``.

Code written for the state ``dict`` of 0.2 keeps working through two facades: reading a
field by name (``state["start"]``, ``state["keys"]`` …, :meth:`DocumentState.to_dict`)
and :meth:`DocumentState.from_dict` (what ``load_state`` and ``save_project`` do with a
mapping).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

import numpy as np

from fdstudio import core
from fdstudio.core import MorphSettings, SettingsError
from fdstudio.core.animation import Animation, is_two_shapes, pair_of
from fdstudio.core.keys import Key, Keyframes, Segment

from .schema import ProjectError

__all__ = ["DocumentState", "unsaid_rules"]


def unsaid_rules(keys: Sequence[Key], segments: Sequence[Segment], loop: bool) -> bool:
    """``as_drawn`` of an animation whose input does not say (a version-2 file, a 0.2
    state dict): the paper's rules when it is two outlines without loop, pairs or pins
    (:func:`fdstudio.core.animation.is_two_shapes`), as version 2 computed such a file."""
    return is_two_shapes([len(k.holes) for k in keys], [k.holes for k in keys], loop,
                         [s.pairs for s in segments], [s.pins for s in segments])


@dataclass(frozen=True, eq=False)
class DocumentState:
    """A document: its animation, the key edited, the frame, the selected k, the view.

    Attributes
    ----------
    keyframes : the animation (keys, segments, loop, ``as_drawn``).
    current_key : the key being edited.
    active : ``"start"`` or ``"end"`` — which end of its segment ``current_key`` is (the
        last key of an open animation is only an end).
    frame, selected_k : the frame shown and the selected frequency.
    view : the saved view fields (``ViewState.to_dict()``).
    origin : the project an autosave was made from (``""`` for none).
    """

    keyframes: Keyframes
    current_key: int = 0
    active: str = "start"
    frame: int = 0
    selected_k: int = 2
    view: Mapping[str, Any] = field(default_factory=dict)
    origin: str = ""

    # -- the current pair --------------------------------------------------------------
    @property
    def pair(self) -> int:
        """The segment being edited (whose ``active`` end is ``current_key``)."""
        kf = self.keyframes
        p = pair_of(self.current_key, self.active, kf.count, kf.loop)
        if p is None:  # the last key of an open animation as a start: the segment it ends
            p = pair_of(self.current_key, "end" if self.active == "start" else "start",
                        kf.count, kf.loop)
        return min(max(p or 0, 0), kf.segment_count - 1)

    def _pair_keys(self) -> tuple[int, int]:
        p = self.pair
        return p, (p + 1) % self.keyframes.count

    @property
    def start(self) -> np.ndarray:
        """The current pair's first key, its vertices."""
        return self.keyframes.keys[self._pair_keys()[0]].points

    @property
    def end(self) -> np.ndarray:
        """The current pair's second key, its vertices."""
        return self.keyframes.keys[self._pair_keys()[1]].points

    @property
    def settings(self) -> MorphSettings:
        """The current pair's settings."""
        return self.keyframes.segments[self.pair].settings

    @property
    def loop(self) -> bool:
        return self.keyframes.loop

    def animation(self) -> Animation:
        """The animation as the engine's one type (what ``fdstudio render`` plays)."""
        return self.keyframes.animation()

    def replace(self, **fields: Any) -> DocumentState:
        """This state with ``fields`` changed."""
        return replace(self, **fields)

    def with_pair(self, start: Any = None, end: Any = None,
                  settings: MorphSettings | None = None) -> DocumentState:
        """This state with the current pair's keys or settings replaced (what code written
        for two shapes does): a new ``start``/``end`` of as many vertices keeps a compound
        key's contour layout, any other count makes the key one contour; a new Q moves the
        later keys."""
        kf = self.keyframes
        a, b = self._pair_keys()
        for idx, z in ((a, start), (b, end)):
            if z is None:
                continue
            z = core.as_complex(z)
            key = kf.keys[idx]
            if not (z.shape == key.points.shape and np.array_equal(z, key.points)):
                kf = kf.replace_key(idx, key.with_points(z))
        if settings is not None and settings != kf.segments[self.pair].settings:
            seg = kf.segments[self.pair]
            segs = list(kf.segments)
            segs[self.pair] = replace(seg, settings=settings)
            kf = replace(kf, segments=tuple(segs))
        return replace(self, keyframes=kf) if kf is not self.keyframes else self

    # -- the 0.2 dict, both ways ---------------------------------------------------------
    @cached_property
    def _legacy(self) -> dict[str, Any]:
        return {"start": np.array(self.start), "end": np.array(self.end),
                "settings": self.settings, "active": self.active, "frame": self.frame,
                "selected_k": self.selected_k, "view": dict(self.view),
                "origin": self.origin, "current_key": self.current_key,
                "as_drawn": self.keyframes.as_drawn, **self.keyframes.state()}

    def to_dict(self) -> dict[str, Any]:
        """The state as the dict of 0.2 (``start``, ``end`` and ``settings`` the current
        pair's; ``keys`` as ``{"contours", "holes", "frame"}``), made once."""
        return dict(self._legacy)

    def __getitem__(self, name: str) -> Any:
        """A field by its 0.2 dict name (:meth:`to_dict`)."""
        return self.to_dict()[name]

    def get(self, name: str, default: Any = None) -> Any:
        return self.to_dict().get(name, default)

    def __contains__(self, name: object) -> bool:
        return name in self.to_dict()

    @classmethod
    def from_dict(cls, state: DocumentState | Mapping[str, Any]) -> DocumentState:
        """A state from the dict of 0.2: two shapes (``start``, ``end``, ``settings``) or
        keys and segments (whose current pair takes ``start``/``end``/``settings`` where
        they differ). A dict that does not say ``as_drawn`` has the paper's rules when
        it is two outlines without loop, pairs or pins, as version 2 meant.

        Raises
        ------
        ProjectError
            A field cannot be read (the message names it).
        """
        if isinstance(state, DocumentState):
            return state
        active = state.get("active", "start")  # the writer and load_state check it
        frame, selected_k = int(state.get("frame", 0)), int(state.get("selected_k", 2))
        view, origin = dict(state.get("view") or {}), str(state.get("origin") or "")
        try:
            if state.get("keys") is None:
                settings = _settings(state.get("settings"), "settings")
                kf = Keyframes((Key.single(_points(state, "start")),
                                Key.single(_points(state, "end"))), (Segment(settings),),
                               as_drawn=True)
                return cls(kf, 0 if active == "start" else 1, active, frame, selected_k, view,
                           origin)
            keys = tuple(Key.from_contours(k["contours"], k["holes"]) for k in state["keys"])
            segs = []
            for i, seg in enumerate(state.get("segments") or ()):
                pins = tuple(((float(a[0]), float(a[1])), (float(b[0]), float(b[1])))
                             for a, b in seg.get("pins") or ())
                segs.append(Segment(_settings(seg.get("settings"), f"segment {i}: settings"),
                                    tuple(tuple(p) for p in seg.get("pairs") or ()), pins))
            loop = bool(state.get("loop", False))
            as_drawn = state.get("as_drawn")
            if as_drawn is None:
                as_drawn = unsaid_rules(keys, segs, loop)
            kf = Keyframes(keys, tuple(segs), loop, bool(as_drawn))
        except (KeyError, TypeError, ValueError, IndexError, core.CurveError) as exc:
            raise ProjectError(f"the state cannot be read: {exc}") from None
        out = cls(kf, int(state.get("current_key", 0)), active, frame, selected_k, view, origin)
        raw = state.get("settings")
        return out.with_pair(state.get("start"), state.get("end"),
                             None if raw is None else _settings(raw, "settings"))


def _settings(raw: Any, where: str) -> MorphSettings:
    if raw is None:
        return MorphSettings()
    if isinstance(raw, MorphSettings):
        return raw
    try:
        return MorphSettings.from_dict(raw)
    except SettingsError as exc:
        raise ProjectError(f"{where}: {exc}") from None


def _points(state: Mapping[str, Any], which: str) -> np.ndarray:
    if which not in state:
        raise ProjectError(f"the {which} shape is missing")
    try:
        return core.clean(state[which])
    except (core.CurveError, TypeError, ValueError) as exc:
        raise ProjectError(f"the {which} shape cannot be saved: {exc}") from None
