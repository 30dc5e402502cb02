"""The interpolation settings as one plain, validated value (shared by GUI, CLI and files)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from typing import Any

from . import valid
from .area_ramp import check_area
from .laws import LAWS, check_ratio, progress
from .modes import MODES, PHASE_MODES, mode_spec
from .pacing import check_pacing
from .phase import default_phases
from .relative_holes import check_holes
from .soft_cast import check_cutoff

__all__ = ["MorphSettings", "SettingsError"]

_RESAMPLE = ("arclength", "pseudo")
#: auto's rankings (fdstudio.core.auto.SCORINGS; core.auto imports more than settings may)
_SCORINGS = ("path", "frames")


class SettingsError(ValueError):
    """Settings that cannot be used; the message is meant for the user."""


def _whole(value) -> bool:
    """Whether ``value`` is a whole number: an int, never a bool (docs/math.md §1)."""
    return isinstance(value, int) and not isinstance(value, bool)


@dataclass(frozen=True)
class MorphSettings:
    """Everything that decides the in-between frames (docs/math.md §4-8, §10-11).

    ``phases`` None means the Fig. 3 proportion (see :func:`default_phases`);
    ``phase_laws`` None means every phase uses ``law``; ``common_n`` None means the
    larger vertex count of the two shapes. ``vary_nu`` (mode ``"auto"`` only) lets auto
    go past its fixed candidates with a cut-off varying along the sequence
    (:func:`fdstudio.core.auto.choose`); a file without it (written before it existed)
    reads as False. ``pacing`` is the clock the law runs on (docs/math.md §20):
    ``"descriptor"`` (the paper's, the default, and what a file without it reads as) or
    ``"visual"`` (even: the same path re-timed by the area it changes). ``cutoff`` (read
    by mode ``"cast"`` only) is casting's cut-off: ``"sharp"`` (the paper's truncation, the
    default, and what a file without it reads as) or ``"soft"`` (a Gaussian of width ν, the
    side phases the heat flow of the keys: :mod:`fdstudio.core.soft_cast`). ``area`` is
    what the in-betweens' filled area follows (docs/math.md §22): ``"path"`` (the path's
    own, the default, and what a file without it reads as) or ``"ramp"`` (each in-between
    scaled onto the linear ramp of the keys' areas). ``scoring`` (read by auto only,
    docs/math.md §21) is how auto ranks: ``"path"`` (new settings) or ``"frames"`` (v0.2's
    ranking: what an auto segment of a file without it reads as, so a saved file keeps its
    frames). Switching to auto from another mode turns ``vary_nu`` on and takes the path
    score, unless the change sets them. ``holes`` (docs/math.md §14): ``"page"`` (every
    contour in the page's coordinates, the default and what a file without it reads as)
    or ``"relative"`` (a paired hole rides with its outer); a shape without holes has the
    same frames either way.
    """

    mode: str = "hfs"
    frames: int = 19
    law: str = "linear"
    ratio: float = 3.0
    law_points: tuple[tuple[float, float], ...] | None = None
    order: str = "high-first"
    alpha: str = "complex"
    translation: str = "law"
    nu: int = 6
    phases: tuple[int, int, int] | None = None
    phase_modes: tuple[str, str, str] = ("hfs", "linear", "hfs")
    phase_laws: tuple[str, str, str] | None = None
    common_n: int | None = None
    resample_method: str = "arclength"
    align: bool = True
    vary_nu: bool = False
    pacing: str = "descriptor"
    cutoff: str = "sharp"
    area: str = "path"
    scoring: str = "path"
    holes: str = "page"

    def __post_init__(self) -> None:
        self.validate()

    # -- validation -------------------------------------------------------------
    def validate(self) -> None:
        """Raise :class:`SettingsError` naming the first bad field."""
        def bad(msg: str):
            raise SettingsError(msg)

        if self.mode not in MODES:
            bad(f"unknown mode {valid.shown(self.mode)}; choose one of {', '.join(MODES)}")
        if not isinstance(self.frames, int) or isinstance(self.frames, bool):
            bad("Q (frames) must be a whole number")
        if not 1 <= self.frames <= 100_000:
            bad("Q (frames) must be between 1 and 100000")
        if self.law not in LAWS:
            bad(f"unknown law {valid.shown(self.law)}; choose one of {', '.join(LAWS)}")
        try:
            check_ratio(self.ratio)
        except ValueError as exc:
            bad(str(exc))
        try:
            progress(max(self.frames, 1), self.law, self.ratio, self.law_points)
        except (TypeError, ValueError) as exc:
            bad(str(exc))
        if self.order not in ("high-first", "low-first"):
            bad(f"unknown substitution order {valid.shown(self.order)}")
        if self.alpha not in ("complex", "real"):
            bad(f"unknown alpha {valid.shown(self.alpha)}")
        if self.translation not in ("law", "uniform"):
            bad(f"unknown translation {valid.shown(self.translation)}")
        if not _whole(self.nu) or self.nu < 1:
            bad("the cut-off ν must be a whole number >= 1")
        if self.phases is not None:
            if len(self.phases) != 3 or any(not _whole(p) or p < 1 for p in self.phases):
                bad("Q1, Q2, Q3 must be three whole numbers >= 1")
            if sum(self.phases) != self.frames:
                bad(f"Q1 + Q2 + Q3 = {sum(self.phases)} must equal Q = {self.frames}")
        if len(self.phase_modes) != 3 or any(m not in PHASE_MODES for m in self.phase_modes):
            bad(f"each casting phase's mode must be one of {', '.join(PHASE_MODES)}")
        if self.phase_laws is not None and (
            len(self.phase_laws) != 3 or any(lw not in LAWS for lw in self.phase_laws)
        ):
            bad("each casting phase's law must be a known law")
        for lw in self.phase_laws or ():
            try:
                progress(2, lw, self.ratio, self.law_points)
            except (TypeError, ValueError) as exc:
                bad(f"phase law {valid.shown(lw)}: {exc}")
        if self.common_n is not None and (not _whole(self.common_n) or self.common_n < 3):
            bad("the common N must be a whole number >= 3")
        if self.resample_method not in _RESAMPLE:
            bad(f"unknown resampling method {valid.shown(self.resample_method)}")
        if not isinstance(self.vary_nu, bool):
            bad("vary_nu must be true or false")
        if self.vary_nu and "vary_nu" not in mode_spec(self.mode).params:
            able = " or ".join(repr(m) for m in MODES if "vary_nu" in mode_spec(m).params)
            bad(f"a varying cut-off (vary_nu) is chosen by mode {able}; it does not apply "
                f"to mode {valid.shown(self.mode)}")
        for check, value in ((lambda v: valid.choice("scoring", v, _SCORINGS), self.scoring),
                             (check_pacing, self.pacing), (check_cutoff, self.cutoff),
                             (check_area, self.area), (check_holes, self.holes)):
            try:
                check(value)
            except ValueError as exc:  # the option's own message, everywhere
                bad(str(exc))
        if "phases" in mode_spec(self.mode).params and self.phases is None and self.frames < 3:
            bad(f"{mode_spec(self.mode).label} needs Q >= 3 (three phases of at least one step)")

    # -- use --------------------------------------------------------------------
    def effective_phases(self) -> tuple[int, int, int]:
        """(Q1, Q2, Q3) actually used by casting."""
        return self.phases if self.phases is not None else default_phases(self.frames)

    def interpolation_options(self) -> dict[str, Any]:
        """Keyword options for :func:`fdstudio.core.interpolate`."""
        opts: dict[str, Any] = {
            "law": self.law,
            "ratio": self.ratio,
            "translation": self.translation,
        }
        if self.law_points is not None:
            opts["points"] = self.law_points
        # beyond the law, only the options this mode reads (its row of the mode table)
        params = mode_spec(self.mode).params
        if "order" in params:
            opts["order"] = self.order
        if "alpha" in params:
            opts["alpha"] = self.alpha
        if "nu" in params:
            opts["nu"] = self.nu
        if "phases" in params:
            opts["phases"] = self.effective_phases()
        if "phase_modes" in params:
            opts["phase_modes"] = self.phase_modes
        if "phase_laws" in params and self.phase_laws is not None:
            opts["phase_laws"] = self.phase_laws
        if "vary_nu" in params:
            opts["vary_nu"] = self.vary_nu
            opts["scoring"] = self.scoring
        if "cutoff" in params and self.cutoff != "sharp":  # sharp is interpolate's default
            opts["cutoff"] = self.cutoff
        if self.pacing != "descriptor":  # the paper's clock is interpolate's default
            opts["pacing"] = self.pacing
        if self.area != "path":  # the path's own area is interpolate's default
            opts["area"] = self.area
        return opts

    def replace(self, **changes) -> MorphSettings:
        """A copy with ``changes`` (validated).

        Changing ``mode`` to one that does not read ``vary_nu`` turns it off unless
        ``changes`` sets it: leaving auto (a combo in the GUI) must not fail on a field
        that only auto reads. Changing it to ``"auto"`` from another mode turns
        ``vary_nu`` on and ``scoring`` to ``"path"`` unless ``changes`` sets them.
        """
        mode = changes.get("mode", self.mode)
        if mode == "auto" and self.mode != "auto":  # into auto: today's auto
            changes.setdefault("vary_nu", True)
            changes.setdefault("scoring", "path")
        if "vary_nu" not in changes and mode in MODES and "vary_nu" not in mode_spec(mode).params:
            changes["vary_nu"] = False
        return replace(self, **changes)

    # -- files ------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        for key in ("law_points", "phases", "phase_modes", "phase_laws"):
            if d[key] is not None:
                d[key] = [list(v) if isinstance(v, tuple) else v for v in d[key]]
        return d

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> MorphSettings:
        """Settings from a dict (e.g. a project file); unknown keys are refused."""
        if not isinstance(data, dict):
            raise SettingsError("settings must be an object")
        names = {f.name for f in fields(cls)}
        unknown = set(data) - names
        if unknown:
            raise SettingsError(f"unknown setting(s): {', '.join(sorted(unknown))}")
        # an auto segment of a file written before auto's path score keeps v0.2's
        # ranking, so its frames (no other mode reads the field)
        kw: dict[str, Any] = ({"scoring": "frames"} if data.get("mode") == "auto"
                              and "scoring" not in data else {})
        for key, value in data.items():
            if key in ("phases", "phase_modes", "phase_laws") and value is not None:
                if not isinstance(value, list | tuple):
                    raise SettingsError(f"{key} must be a list of three values")
                value = tuple(value)
            elif key == "law_points" and value is not None:
                if not isinstance(value, list | tuple) or not all(
                    isinstance(p, list | tuple) and len(p) == 2 for p in value
                ):
                    raise SettingsError("law_points must be a list of [t, s] pairs")
                value = tuple((float(p[0]), float(p[1])) for p in value)
            elif key == "ratio":
                if isinstance(value, bool) or not isinstance(value, int | float):
                    raise SettingsError("ratio must be a number")
                value = float(value)
            elif key in ("align", "vary_nu") and not isinstance(value, bool):
                raise SettingsError(f"{key} must be true or false")
            kw[key] = value
        try:
            return cls(**kw)
        except TypeError as exc:
            raise SettingsError(str(exc)) from None
