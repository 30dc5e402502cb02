"""The table of interpolation modes: one row per mode, read by every consumer.

``interpolate`` checks its ``mode`` against :data:`MODES`; ``MorphSettings`` validates
against it; the CLI builds its ``--mode`` choices and help from it; the timeline builds
its mode combo, tooltips, which parameters are shown, and the casting-phase combos from
it. Adding a mode is the engine function plus one row here (docs/architecture.md).
"""

from __future__ import annotations

from dataclasses import dataclass

from . import valid

__all__ = ["ModeSpec", "MODE_TABLE", "MODES", "PHASE_MODES", "mode_spec"]


@dataclass(frozen=True)
class ModeSpec:
    """One interpolation mode.

    name : the key used by the API, project files and the CLI.
    label : the short text shown in combos ("HFS").
    tooltip : one or two sentences for the GUI and the CLI help, in words (no §-refs
        the user never sees).
    params : the names of the ``MorphSettings`` fields that this mode reads beyond the
        law (``"order"``, ``"alpha"``, ``"nu"``, ``"phases"``, ``"phase_modes"``,
        ``"phase_laws"``, ``"synthesis"``, ``"vary_nu"``, ``"cutoff"``); the GUI enables only
        these.
    casting_phase : whether the mode may run one phase of casting.
    """

    name: str
    label: str
    tooltip: str
    params: tuple[str, ...] = ()
    casting_phase: bool = False


MODE_TABLE: tuple[ModeSpec, ...] = (
    ModeSpec(
        "linear", "linear",
        "Linear: every descriptor moves in a straight line, c_q = (1−s)·c_0 + s·c_Q — the "
        "same as moving every vertex straight.",
        (), True,
    ),
    ModeSpec(
        "hfs", "HFS",
        "High-frequency substitution: the components of highest |k| are replaced first, "
        "so the distance from the start follows the chosen law exactly.",
        ("order", "alpha", "synthesis"), True,
    ),
    ModeSpec(
        "cast", "casting",
        "Casting: low-pass the start to ν, morph the two smoothed shapes, then restore the "
        "end's detail — three phases Q1, Q2, Q3, each with its own mode and law.",
        ("nu", "cutoff", "phases", "phase_modes", "phase_laws", "order", "alpha"), False,
    ),
    ModeSpec(
        "polar", "polar",
        "Polar (beyond the paper): each c(k)'s amplitude and phase are interpolated apart, "
        "so rotating shapes turn instead of collapsing.",
        (), True,
    ),
    ModeSpec(
        "auto", "auto",
        "Auto: tries linear, HFS both ways, casting at several ν and phase lengths, polar, "
        "and a few start vertices, and keeps the sequence with the fewest self-crossing "
        "frames (then the truest area, then the most even steps).",
        ("vary_nu",), False,
    ),
)

MODES: tuple[str, ...] = tuple(m.name for m in MODE_TABLE)
PHASE_MODES: tuple[str, ...] = tuple(m.name for m in MODE_TABLE if m.casting_phase)
_BY_NAME = {m.name: m for m in MODE_TABLE}


def mode_spec(name: str) -> ModeSpec:
    """The row of mode ``name``; ``ValueError`` naming the choices otherwise."""
    try:
        return _BY_NAME[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown mode {valid.shown(name)}; choose one of "
                         f"{', '.join(MODES)}") from None
