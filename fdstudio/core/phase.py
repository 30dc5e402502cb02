"""What every interpolation mode shares: a phase's settings (:class:`_Phase`), the choices
of translation, HFS order and α, and casting's default phase lengths (docs/math.md §8).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import valid

_TRANSLATIONS = ("law", "uniform")
_ORDERS = ("high-first", "low-first")
_ALPHAS = ("complex", "real")
_SYNTHESIS = ("batched", "incremental")


@dataclass(frozen=True)
class _Phase:
    mode: str
    law: str
    ratio: float
    points: tuple | None
    translation: str
    order: str
    alpha: str


def default_phases(frames: int) -> tuple[int, int, int]:
    """Phase lengths Q1, Q2, Q3 in the paper's Fig. 3 proportion 8 : 3 : 8."""
    q = valid.count("frames", frames, hi=valid.MAX_SAMPLES)
    if q < 3:
        raise ValueError("casting needs Q >= 3 (three phases of at least one step)")
    q2 = max(1, round(q * 3 / 19))
    q1 = max(1, (q - q2) // 2)
    q3 = q - q1 - q2
    if q3 < 1:
        q1, q2, q3 = 1, q - 2, 1
    return q1, q2, q3


def _check_choice(name: str, value, allowed) -> None:
    valid.choice(name, value, allowed)


def _translation_progress(s: np.ndarray, translation: str) -> np.ndarray:
    if translation == "law":
        return s
    return np.linspace(0.0, 1.0, s.size)
