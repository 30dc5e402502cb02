"""The timeline's "Suggest" button (issue 16 §3): auto's best settings, shown to pick from.

A click runs :func:`fdstudio.core.auto.choose` on the current segment's matched pair in a
worker thread (polled by a QTimer, as the import dialog does) behind a progress dialog
whose Cancel throws the result away. The best :data:`SHOWN` candidates then appear as small
multiples — each an onion of a few frames of its sequence, with its label and scores
(crossing frames, area deviation), the current setting's scores above for comparison — and
a click on one applies it as ONE undoable :class:`~fdstudio.model.SetSettingsCommand`.

Only plain :class:`~fdstudio.core.MorphSettings` fields are suggested: auto runs with
``reindex=False`` (no start shift or reversal, which are not settings of a segment — the
correspondence belongs to the matching), and Q and the progress law stay as they are.
A compound key's contours would need a setting each, which one segment cannot hold; for
them the one suggestion is mode "auto", which chooses per contour pair when the frames
are computed.

Each suggestion is offered on both clocks (docs/math.md §20): the dialog's "Even pacing"
box shows — and a click then applies — the same candidates with the other pacing, their
frames and scores computed by the worker too (auto's own scoring does not yet weigh
pacing). Likewise with the area (docs/math.md §22): the "Keep area true" box shows them
with the other area setting, each in-between scaled onto the ramp of the keys' areas (or
not), on either clock.
"""

from __future__ import annotations

import threading
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np
from PySide6.QtCore import QObject, QPointF, Qt, QTimer, Signal
from PySide6.QtGui import QColor, QIcon, QImage, QPainter, QPen, QPixmap
from PySide6.QtWidgets import (
    QCheckBox,
    QDialog,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QProgressDialog,
    QPushButton,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from fdstudio import core
from fdstudio.core import MorphSettings, auto
from fdstudio.core import quality as qual
from fdstudio.core.area_ramp import ramp_areas
from fdstudio.core.interpolate import default_phases
from fdstudio.core.laws import progress
from fdstudio.core.modes import MODE_TABLE
from fdstudio.io.frame_render import FrameRenderer, Style, fit_view, polygon_from_points
from fdstudio.model import SetSettingsCommand

__all__ = ["SHOWN", "Suggestion", "SuggestController", "SuggestDialog", "suggestions",
           "settings_of"]

#: How many of auto's best candidates are shown.
SHOWN = 6
#: Thumbnail size (px) and how many frames each onion draws (the two ends included).
THUMB = 150
ONION_FRAMES = 5
#: The worker is polled this often (ms).
POLL_MS = 30
#: The progress dialog appears only if the search takes longer than this (ms).
PROGRESS_DELAY_MS = 300
COMPOUND_LABEL = "Let auto choose per contour"


@dataclass(frozen=True)
class Suggestion:
    """One candidate as the dialog shows it: settings to apply, scores, its frames."""

    label: str
    settings: MorphSettings
    crossing_frames: int | None
    area_deviation: float | None
    frames: np.ndarray | None
    frame_crossings: np.ndarray | None


@dataclass(frozen=True)
class SearchResult:
    """What the worker hands back: the current setting scored, the best candidates."""

    current: Suggestion
    candidates: list[Suggestion]
    thread_id: int  # the worker thread (tests check it is not the GUI's)
    #: the same candidates with the other pacing (docs/math.md §20), in the same order
    other_pacing: tuple[Suggestion, ...] = ()
    #: … with the other area setting (docs/math.md §22), and with both the other pacing
    #: and the other area
    other_area: tuple[Suggestion, ...] = ()
    other_both: tuple[Suggestion, ...] = ()


def settings_of(current: MorphSettings, candidate: dict[str, Any]) -> MorphSettings:
    """``current`` with a candidate's mode fields (:func:`auto.choose` keywords); Q and the
    law stay. Casting phases in the Fig. 3 proportion become None ("auto" phases), which is
    the same frames and keeps the proportion when Q changes later."""
    mode = candidate["mode"]
    changes: dict[str, Any] = {"mode": mode}
    if "order" in candidate:
        changes["order"] = candidate["order"]
    if "nu" in candidate:
        changes["nu"] = int(candidate["nu"])
    if "phases" in candidate:
        ph = tuple(int(p) for p in candidate["phases"])
        changes["phases"] = None if ph == default_phases(current.frames) else ph
    if "phase_modes" in candidate:
        changes["phase_modes"] = tuple(candidate["phase_modes"])
    if mode == "cast":  # a candidate without a cut-off is the paper's casting
        changes["cutoff"] = candidate.get("cutoff", "sharp")
    if "pacing" in candidate:  # auto's path score chose the clock too (docs/math.md §21)
        changes["pacing"] = candidate["pacing"]
    if "shift" in candidate or "reverse" in candidate or "frame_nu" in candidate:
        raise ValueError(f"candidate {candidate!r} is not plain settings (reindex must be off)")
    new = current.replace(**changes)
    new.validate()
    return new


def _law_options(s: MorphSettings) -> dict[str, Any]:
    opts: dict[str, Any] = {"law": s.law, "ratio": s.ratio, "translation": s.translation}
    if s.law_points is not None:
        opts["points"] = s.law_points
    return opts


def suggestions(pair: tuple[np.ndarray, np.ndarray], current: MorphSettings,
                shown: int = SHOWN) -> SearchResult:
    """Score ``current`` and auto's ``shown`` best candidates on a matched single-contour
    pair (runs in the worker thread; numpy only)."""
    a, b = pair
    q = current.frames
    law = _law_options(current)
    s = progress(q, current.law, current.ratio, current.law_points)
    # plain settings only: no varying cut-off (a frame_nu list is not a segment setting);
    # ranked as the buttons show them, by crossing frames and area (v0.2's score)
    _, _, table = auto.choose(a, b, q, reindex=False, vary_nu=False, scoring="frames", **law)
    z = core.interpolate(a, b, q, current.mode, **current.interpolation_options())
    sc = qual.sequence_score(z, s=s)
    now = Suggestion("current: " + current.mode, current, sc.crossing_frames,
                     float(sc.area_deviation), z, np.asarray(sc.frame_crossings))
    out: list[Suggestion] = []
    other: list[Suggestion] = []
    other_area: list[Suggestion] = []
    other_both: list[Suggestion] = []
    for cand in table[:shown]:
        settings = settings_of(current, cand.settings)
        # each clock's frames on the path's own area; the area ramp scales those
        # (interpolate(area="ramp") is ramp_areas of them, bit for bit)
        as_path = settings.replace(area="path")
        frames = core.interpolate(a, b, q, as_path.mode, **as_path.interpolation_options())
        paced = as_path.replace(pacing=_OTHER[settings.pacing])
        paced_frames = core.interpolate(a, b, q, paced.mode, **paced.interpolation_options())
        for clock, base, mine, flipped in ((settings, frames, out, other_area),
                                           (paced, paced_frames, other, other_both)):
            for area, into in ((settings.area, mine), (_OTHER_AREA[settings.area], flipped)):
                chosen = clock.replace(area=area)
                z = ramp_areas(base, s) if area == "ramp" else base
                if chosen.pacing == "descriptor" and area == "path":
                    # auto's table scored these very frames
                    into.append(Suggestion(cand.label, chosen, cand.crossing_frames,
                                           float(cand.area_deviation), z,
                                           qual.crossing_counts(z)))
                else:
                    into.append(_scored(cand.label, chosen, z, s))
    return SearchResult(now, out, threading.get_ident(), tuple(other), tuple(other_area),
                        tuple(other_both))


#: The other clock of each pacing (what the dialog's "Even pacing" box swaps to).
_OTHER = {"descriptor": "visual", "visual": "descriptor"}
#: The other area setting (what the dialog's "Keep area true" box swaps to).
_OTHER_AREA = {"path": "ramp", "ramp": "path"}


def _scored(label: str, settings: MorphSettings, frames: np.ndarray, s) -> Suggestion:
    sc = qual.sequence_score(frames, s=s)
    return Suggestion(label, settings, sc.crossing_frames, float(sc.area_deviation), frames,
                      np.asarray(sc.frame_crossings))


def _per_contour_result(current: MorphSettings) -> SearchResult:
    now = Suggestion("current: " + current.mode, current, None, None, None, None)
    chosen = current.replace(mode="auto")
    cand = Suggestion(COMPOUND_LABEL, chosen, None, None, None, None)
    flips = [chosen.replace(pacing=_OTHER[chosen.pacing]),
             chosen.replace(area=_OTHER_AREA[chosen.area]),
             chosen.replace(pacing=_OTHER[chosen.pacing], area=_OTHER_AREA[chosen.area])]
    other, other_area, other_both = (
        (Suggestion(COMPOUND_LABEL, f, None, None, None, None),) for f in flips)
    return SearchResult(now, [cand], threading.get_ident(), other, other_area, other_both)


def onion_image(sug: Suggestion, size: int = THUMB) -> QImage:
    """A few frames of the sequence drawn over each other: the ends dark, the in-betweens
    grey, a frame that crosses itself red."""
    style = Style(width=size, height=size, margin=6.0, stroke_width=1.0)
    img = FrameRenderer(style).new_image()
    if sug.frames is None:
        return img
    frames = sug.frames
    view = fit_view(frames)
    mapping = FrameRenderer(style, view).mapping(frames[0])
    q = frames.shape[0] - 1
    picks = sorted({round(i * q / (ONION_FRAMES - 1)) for i in range(ONION_FRAMES)})
    p = QPainter(img)
    try:
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        for f in picks:
            crosses = sug.frame_crossings is not None and sug.frame_crossings[f] > 0
            end = f in (0, q)
            colour = QColor("#d62728") if crosses else QColor("#1b1b1b" if end else "#9a9a9a")
            p.setPen(QPen(colour, 1.4 if end else 1.0))
            p.setBrush(Qt.BrushStyle.NoBrush)
            p.drawPolygon(polygon_from_points(mapping.points(frames[f])))
        # every crossing frame, also those between the ones drawn: a red dot per frame
        if sug.frame_crossings is not None:
            p.setPen(Qt.PenStyle.NoPen)
            p.setBrush(QColor("#d62728"))
            for f in np.flatnonzero(sug.frame_crossings):
                p.drawEllipse(QPointF(4 + (size - 8) * f / max(q, 1), size - 3), 1.5, 1.5)
    finally:
        p.end()
    return img


def score_text(sug: Suggestion) -> str:
    if sug.crossing_frames is None:
        return "scored on the whole shape (crossings between contours too) once computed"
    return f"{sug.crossing_frames} crossing frames, area dev. {sug.area_deviation:.3g}"


class SuggestDialog(QDialog):
    """The small multiples; ``chosen`` is emitted with the one clicked."""

    chosen = Signal(object)
    # the search shown; it hides QDialog.result(), which nothing here calls (a public
    # name the tests and the timeline read, kept)
    result: SearchResult  # type: ignore[assignment]  # hides QDialog.result() by design

    def __init__(self, result: SearchResult, per_contour: bool,
                 parent: QWidget | None = None, segment: str = "") -> None:
        super().__init__(parent)
        # in an animation of several keys: which segment the suggestions are for
        self.setWindowTitle(f"Suggested settings for {segment}" if segment
                            else "Suggested settings")
        self.result = result
        lay = QVBoxLayout(self)
        mode = result.current.settings.mode
        label = next((m.label for m in MODE_TABLE if m.name == mode), mode)
        where = f"{segment} now" if segment else "Now"
        scored = result.current.crossing_frames is not None
        # a compound key's current setting is not scored here: its mode only
        self.head = head = QLabel(f"{where} ({label}): {score_text(result.current)}" if scored
                                  else f"{where}: {label}")
        head.setStyleSheet("font-weight: bold;")
        row = QHBoxLayout()
        if result.current.frames is not None:
            # the current sequence drawn the same way, its crossing frames red, to compare
            self.current_thumb = QLabel()
            self.current_thumb.setPixmap(QPixmap.fromImage(onion_image(result.current, 90)))
            row.addWidget(self.current_thumb)
        row.addWidget(head, 1)
        lay.addLayout(row)
        if per_contour:
            note = QLabel("These keys are compound: one setting per contour pair does not fit "
                          "a segment, so the suggestion is mode \"auto\", which chooses for "
                          "each contour pair itself.")
            note.setWordWrap(True)
            lay.addWidget(note)
        #: "Even pacing": the candidates on the visual clock (docs/math.md §20)
        self.even = QCheckBox("Even pacing")
        self.even.setToolTip(
            "Show and apply the candidates re-timed so that each step changes the filled "
            "area by its share of the law (the uniform law: every step equally) instead of "
            "spending descriptor distance; the same paths, the end frames the keys")
        self.even.setChecked(result.current.settings.pacing == "visual")
        self.even.setEnabled(len(result.other_pacing) == len(result.candidates))
        self.even.toggled.connect(self._show_candidates)
        #: "Keep area true": the candidates on the area ramp (docs/math.md §22)
        self.area = QCheckBox("Keep area true")
        self.area.setToolTip(
            "Show and apply the candidates with each in-between enlarged or shrunk about "
            "its centre so its filled area goes steadily from the start's to the end's "
            "along the law; the same outlines otherwise, no frame starts or stops "
            "crossing, the end frames the keys")
        self.area.setChecked(result.current.settings.area == "ramp")
        self.area.setEnabled(len(result.other_area) == len(result.candidates)
                             == len(result.other_both))
        self.area.toggled.connect(self._show_candidates)
        boxes = QHBoxLayout()
        boxes.addWidget(self.even)
        boxes.addWidget(self.area)
        boxes.addStretch(1)
        lay.addLayout(boxes)
        grid = QGridLayout()
        lay.addLayout(grid)
        self.buttons: list[QToolButton] = []
        for i in range(len(result.candidates)):
            btn = QToolButton()
            btn.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextUnderIcon)
            btn.clicked.connect(lambda _=False, i=i: self._choose(self.shown()[i]))
            grid.addWidget(btn, i // 3, i % 3)
            self.buttons.append(btn)
        self._show_candidates()

    def shown(self) -> list[Suggestion]:
        """The candidates the buttons show now: with the current pacing and area, or the
        other ones where "Even pacing" and "Keep area true" say otherwise."""
        res = self.result
        if not res.candidates:
            return []
        now = res.candidates[0].settings
        pacing = ("visual" if self.even.isChecked() else "descriptor") != now.pacing
        area = ("ramp" if self.area.isChecked() else "path") != now.area
        pick = {(False, False): res.candidates, (True, False): res.other_pacing,
                (False, True): res.other_area, (True, True): res.other_both}[(pacing, area)]
        return list(pick) if pick else list(res.candidates)

    def _show_candidates(self, *_args) -> None:
        for btn, sug in zip(self.buttons, self.shown(), strict=True):
            if sug.frames is not None:
                pix = QPixmap.fromImage(onion_image(sug))
                btn.setIcon(QIcon(pix))
                btn.setIconSize(pix.size())
            even = ", even pacing" if sug.settings.pacing == "visual" else ""
            even += ", area kept true" if sug.settings.area == "ramp" else ""
            btn.setText(f"{sug.label}{even}\n{score_text(sug)}")
            btn.setToolTip(f"Apply {sug.label}{even} to this segment (one undo step)")

    def _choose(self, sug: Suggestion) -> None:
        self.chosen.emit(sug)
        self.accept()


class SuggestController(QObject):
    """The Suggest button and what it starts. ``message`` carries status-bar sentences."""

    message = Signal(str)
    #: (the settings applied, the per-frame crossings of the setting they replaced)
    applied = Signal(object, object)
    #: emitted with the dialog once it is shown (tests and callers reach it here)
    dialog_shown = Signal(object)

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self._parent = parent
        self.button = QPushButton("Suggest")
        self.button.setToolTip("Try auto's candidate settings on this segment and show the "
                               "best, with their crossing frames and area deviation; a click "
                               "applies one (undoable)")
        self.button.clicked.connect(self.start)
        self._future: Future | None = None
        self._progress: QProgressDialog | None = None
        self._timer = QTimer(self)
        self._timer.setInterval(POLL_MS)
        self._timer.timeout.connect(self._poll)
        # whether a key has several contours: one setting per contour pair does not fit a
        # segment, and the search gives way to "auto", which chooses for each pair
        self._per_contour = False
        self.dialog: SuggestDialog | None = None

    def running(self) -> bool:
        return self._future is not None

    def start(self) -> None:
        """Start the search for the current segment (ignored while one runs)."""
        if self._future is not None:
            return
        doc = self.document
        kf = doc.keyframes
        self._per_contour = any(len(k.holes) > 1 for k in kf.keys)
        settings = doc.settings
        pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="fdstudio-suggest")
        if self._per_contour:
            self._future = pool.submit(_per_contour_result, settings)
        else:
            pair = doc.matched_pair()
            self._future = pool.submit(suggestions, pair, settings)
        pool.shutdown(wait=False)  # the thread ends with its search; nothing waits for it
        self._segment = doc.current_segment
        self._settings = settings
        box = QProgressDialog("Trying auto's candidates…", "Cancel", 0, 0, self._parent)
        box.setWindowTitle("Suggest")
        box.setWindowModality(Qt.WindowModality.WindowModal)
        box.setMinimumDuration(PROGRESS_DELAY_MS)
        box.setAutoClose(False)
        box.setAutoReset(False)
        box.canceled.connect(self.cancel)
        box.setValue(0)
        self._progress = box
        self.button.setEnabled(False)
        self._timer.start()

    def cancel(self) -> None:
        """Forget the running search: its result is thrown away, the document untouched."""
        if self._future is None:
            return
        self._finish()
        self.message.emit("Suggest cancelled")

    def _finish(self) -> None:
        self._timer.stop()
        self._future = None
        if self._progress is not None:
            self._progress.canceled.disconnect(self.cancel)
            self._progress.reset()
            self._progress.deleteLater()
            self._progress = None
        self.button.setEnabled(True)

    def _poll(self) -> None:
        future = self._future
        if future is None or not future.done():
            return
        self._finish()
        doc = self.document
        if doc.current_segment != self._segment or doc.settings != self._settings:
            # the user moved on while it ran: the candidates are for settings gone
            self.message.emit("Suggest: the segment changed meanwhile; press Suggest again")
            return
        try:
            result = future.result()
        except ValueError as exc:
            self.message.emit(f"Suggest failed: {exc}")
            return
        segment = doc.segment_name(self._segment) if doc.segment_count() > 1 else ""
        dlg = SuggestDialog(result, self._per_contour, self._parent, segment=segment)
        dlg.chosen.connect(self.apply)
        self.dialog = dlg
        dlg.show()
        self.dialog_shown.emit(dlg)

    def apply(self, sug: Suggestion) -> None:
        """Apply a suggestion to the current segment: one undo step."""
        doc = self.document
        if sug.settings == doc.settings:
            self.message.emit(f"{sug.label} is already the setting")
            return
        before = self.dialog.result if self.dialog is not None else None
        doc.undo_stack.push(SetSettingsCommand(doc, sug.settings,
                                               text=f"Suggested: {sug.label}", merge=False))
        self.message.emit(f"Applied {sug.label} ({score_text(sug)})")
        if before is not None and before.current.frame_crossings is not None:
            self.applied.emit(sug.settings, before.current.frame_crossings)
