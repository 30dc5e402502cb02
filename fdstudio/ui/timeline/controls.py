"""The interpolation settings of the timeline: mode and each mode's parameters, the
pacing (the clock the law runs on: descriptor distance or the visual change, docs/math.md
§20) and the area (the path's own, or kept true on the ramp of the keys' areas, §22).

They are the settings of the document's current segment (``document.settings``: the
segment under the playhead, which the timeline makes current), named in a label ("Key 2 →
Key 3") when the animation has more than two keys. Every change is one
:class:`~fdstudio.model.SetSettingsCommand` on that segment (spin-box streams merge into
one undo step; choices from a list do not); the widgets show ``document.settings``
again on every ``settings_changed`` with their signals blocked, and only the parameters
of the current mode are shown (docs/math.md §4–8).

The modes, their labels and tooltips, which parameters each one reads and which may run a
casting phase all come from the table :data:`fdstudio.core.modes.MODE_TABLE`: adding a mode
adds its combo entry here without a change to this module.
"""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QSizePolicy,
    QSpinBox,
    QWidget,
)

from fdstudio.core import SettingsError
from fdstudio.core.modes import MODE_TABLE, PHASE_MODES, mode_spec
from fdstudio.io.limits import MAX_FRAMES, frame_budget_problem
from fdstudio.model import SetSettingsCommand

from .law_curve import DEFAULT_POINTS, LawCurveEditor

__all__ = ["SettingsControls", "LAW_LABELS", "PACING_LABELS", "PACING_TIP", "AREA_LABELS",
           "AREA_TIP", "CUTOFF_LABELS", "CUTOFF_TIP", "HOLES_LABELS", "HOLES_TIP",
           "mode_combo", "mode_tooltip", "shown_params"]

LAW_LABELS = {
    "uniform": "uniform", "linear": "linear (ratio r)", "ease": "ease in-out",
    "ease-in": "ease in", "ease-out": "ease out", "curve": "drawn curve",
}
#: Short names for the casting phases' law combos (their popups' tooltips say the rest).
PHASE_LAW_LABELS = {"linear": "linear", "ease": "ease", "curve": "curve"}
#: The clocks the law runs on (docs/math.md §20), as the pacing combo shows them.
PACING_LABELS = {"descriptor": "Descriptor", "visual": "Even"}
PACING_TIP = (
    "Pacing: the clock the law runs on. Descriptor (the paper's clock): the law spends "
    "descriptor distance, so a path may hold for several frames and then change almost "
    "all at once. Even: the same path re-timed so that each step changes the filled area "
    "by its share of the law — with the uniform law every step changes it equally. The "
    "first and last frames stay the keys."
)
#: Where a paired hole moves (docs/math.md §14), as the holes combo shows it.
#: (a check box of two states, :attr:`SettingsControls.holes`: the three rows have no
#: room left for it with a desktop's font, so the timeline pane puts it in the free third
#: place of its playback column, below the onion skin)
HOLES_LABELS = {"page": "Fixed on the page", "relative": "Ride with outer"}
HOLES_TIP = (
    "Holes ride with their outer. Off (fixed on the page): every contour is interpolated "
    "in the page's coordinates, so a hole may slide out through its outline when the "
    "outline moves and shrinks. On (ride with outer): a paired hole is moved and scaled "
    "with its outer's bounding box, so it stays inside it. The first and last frames stay "
    "the keys; a shape without holes is the same either way."
)
PACING_ITEM_TIPS = {
    "descriptor": "The law spends descriptor distance (the paper's clock)",
    "visual": "The law spends the visual change, the area of the symmetric difference "
              "between frames: the uniform law makes every step change the area equally",
}
#: What the in-betweens' filled area follows (docs/math.md §22), as the area combo shows it.
AREA_LABELS = {"path": "Free area", "ramp": "True area"}
AREA_TIP = (
    "Area: how much of the picture each in-between fills. Free area: whatever the mode's "
    "path gives, so a shape may thin to a sliver half way. True area: each in-between is "
    "enlarged or shrunk about its centre, without changing its outline's shape, so its "
    "filled area goes steadily from the start's to the end's along the law. No frame "
    "starts or stops folding over itself; the first and last frames stay the keys."
)
AREA_ITEM_TIPS = {
    "path": "Each in-between fills what its path gives",
    "ramp": "Each in-between scaled about its centre so its filled area is on the straight "
            "line from the start's area to the end's",
}

#: Casting's cut-offs (docs/math.md §8, soft casting), as the undo steps name them. The
#: timeline shows them as one "soft" box beside ν (unchecked: sharp): casting's second row
#: has no room for a combo at 1024 px with a desktop's 10 pt font.
CUTOFF_LABELS = {"sharp": "Sharp", "soft": "Soft (Gaussian)"}
CUTOFF_TIP = (
    "Cut-off: how casting smooths the two shapes. Sharp (unchecked, the paper's): keep the "
    "components up to ν and drop the rest at once, which can leave ripples that loop on "
    "thin shapes. Soft (Gaussian), checked: fade the components out gradually with a width "
    "of ν; the first and last phases then smooth the key shape continuously instead of "
    "substituting, and only the middle phase's mode is used. A small ν (1 or 2) morphs two "
    "near-ellipses, which rarely fold."
)

def mode_tooltip(name: str) -> str:
    """The tooltip of mode ``name`` from the table (its label when the row has none)."""
    spec = mode_spec(name)
    return spec.tooltip or spec.label


def mode_combo(tip: str, names: tuple[str, ...] | None = None) -> QComboBox:
    """A combo of the modes ``names`` (default: every mode in the table, in its order),
    each entry with the table's label, its name as data, and its tooltip."""
    box = QComboBox()
    for name in (names if names is not None else tuple(m.name for m in MODE_TABLE)):
        box.addItem(mode_spec(name).label, name)
        box.setItemData(box.count() - 1, mode_tooltip(name), Qt.ItemDataRole.ToolTipRole)
    box.setToolTip(tip)
    return box


def shown_params(mode: str, phase_modes: tuple[str, ...] = ()) -> frozenset[str]:
    """The ``MorphSettings`` fields that ``mode`` reads, so the controls show only these.

    A mode that runs phases (``"phase_modes"`` among its parameters) reads a parameter it
    shares with a phase mode only when one of its phases uses that mode: casting with three
    linear phases has no HFS order to set.
    """
    own = set(mode_spec(mode).params)
    if "phase_modes" not in own:
        return frozenset(own)
    shared = own & {p for m in PHASE_MODES for p in mode_spec(m).params}
    used = {p for m in phase_modes for p in mode_spec(m).params}
    return frozenset((own - shared) | (shared & used))


def _combo(items: dict[str, str], tip: str) -> QComboBox:
    box = QComboBox()
    for key, label in items.items():
        box.addItem(label, key)
    box.setToolTip(tip)
    return box


def _spin(lo: int, hi: int, tip: str) -> QSpinBox:
    box = QSpinBox()
    box.setRange(lo, hi)
    box.setKeyboardTracking(False)  # one value per Enter/arrow, not one per keystroke
    box.setToolTip(tip)
    return box


def _set_combo(box: QComboBox, key: str) -> None:
    i = box.findData(key)
    if i >= 0:
        box.setCurrentIndex(i)


class _Field(QWidget):
    """A label and its editor, hidden together."""

    def __init__(self, label: str, *widgets: QWidget) -> None:
        super().__init__()
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(3)
        if label:
            text = QLabel(label)
            text.setToolTip(widgets[0].toolTip())
            text.setBuddy(widgets[0])
            lay.addWidget(text)
        for w in widgets:
            lay.addWidget(w)


class SettingsControls(QWidget):
    """Mode, Q, law (r or a drawn curve), translation, pacing, area, holes, HFS order and
    α, casting ν, cut-off, phases."""

    def __init__(self, document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.document = document
        self.mode = mode_combo("Interpolation mode")
        self.frames = _spin(1, MAX_FRAMES, "Q: the number of steps; the sequence has Q + 1 frames")
        self.law = _combo(LAW_LABELS, "Progress law s(q): how the distance budget is spent "
                                      "along the frames")
        self.ratio = QDoubleSpinBox()
        self.ratio.setRange(0.05, 100.0)
        self.ratio.setDecimals(2)
        self.ratio.setSingleStep(0.25)
        self.ratio.setKeyboardTracking(False)
        self.ratio.setToolTip("r = δ(Q)/δ(1): the last step over the first (r > 1 speeds up, "
                              "as in the paper's Fig. 2; r = 1 is uniform)")
        self.curve = LawCurveEditor()
        self.translation = _combo({"law": "with the law", "uniform": "uniform"},
                                  "How the centroid c(0) moves: with s(q), or uniformly q/Q")
        self.pacing = _combo(PACING_LABELS, PACING_TIP)
        for i, key in enumerate(PACING_LABELS):
            self.pacing.setItemData(i, PACING_ITEM_TIPS[key], Qt.ItemDataRole.ToolTipRole)
        self.area = _combo(AREA_LABELS, AREA_TIP)
        for i, key in enumerate(AREA_LABELS):
            self.area.setItemData(i, AREA_ITEM_TIPS[key], Qt.ItemDataRole.ToolTipRole)
        self.holes = QCheckBox("holes ride")
        self.holes.setToolTip(HOLES_TIP)
        self.order = _combo({"high-first": "high |k| first", "low-first": "low |k| first"},
                            "HFS substitution order: the paper's descending |k|, or reversed")
        self.alpha = _combo({"complex": "complex α", "real": "real α"},
                            "Partial component: on the semicircle (complex α, exact distance "
                            "law) or on the straight line (real α)")
        self.nu = _spin(1, 100_000, "ν: the cut-off; the cast shapes keep |k| ≤ ν (sharp) or "
                                    "fade out past it (soft)")
        self.cutoff = QCheckBox("soft")
        self.cutoff.setToolTip(CUTOFF_TIP)
        self.q1 = _spin(1, 100_000, "Q1: frames from the start to its cast z'0")
        self.q2 = _spin(1, 100_000, "Q2: frames from cast to cast, z'0 → z'Q")
        self.q3 = _spin(1, 100_000, "Q3: frames from the end's cast z'Q to the end")
        self.auto_phases = QCheckBox("auto")
        self.auto_phases.setToolTip("Q1 : Q2 : Q3 in the paper's Fig. 3 proportion 8 : 3 : 8")
        self.phase_modes = [mode_combo(f"Mode of phase {i + 1}", PHASE_MODES) for i in range(3)]
        # the phase laws' short names (the ratio r is the main law's), so the pacing combo
        # fits beside them in a 1024 px window with a desktop's 10 pt font
        same = {"": "= law", **LAW_LABELS, **PHASE_LAW_LABELS}
        self.phase_laws = [
            _combo(same, f"Progress law of phase {i + 1}: each phase may spend its distance "
                         "its own way; '= law' follows the main law")
            for i in range(3)
        ]
        for law_box in self.phase_laws:  # the full name of each short one
            for i in range(1, law_box.count()):
                law_box.setItemData(i, LAW_LABELS[law_box.itemData(i)],
                                    Qt.ItemDataRole.ToolTipRole)
        self.segment = QLabel()
        self.segment.setToolTip("The segment whose settings these are: the one under the "
                                "playhead")
        self.segment.setStyleSheet("font-weight: bold;")
        self.message = QLabel()
        self.message.setStyleSheet("color: #d62728;")
        self.message.setWordWrap(False)

        self._f_ratio = _Field("r", self.ratio)
        self._f_curve = _Field("", self.curve)
        self._f_order = _Field("order", self.order)
        self._f_alpha = _Field("", self.alpha)
        self._f_nu = _Field("ν", self.nu, self.cutoff)
        self._f_phases = _Field("Q1/Q2/Q3", self.q1, self.q2, self.q3, self.auto_phases)
        self._f_phase_modes = _Field("phases", *self.phase_modes)
        self._f_phase_laws = _Field("laws", *self.phase_laws)

        # Three short rows, each field at a fixed place: a field the mode does not read is
        # hidden but keeps its room (retainSizeWhenHidden), so nothing moves when the mode or
        # the law changes, and the widest mode (casting) still fits a 1024 px window.
        for f in (self._f_ratio, self._f_curve, self._f_order, self._f_alpha, self._f_nu,
                  self._f_phases, self._f_phase_modes, self._f_phase_laws):
            policy = f.sizePolicy()
            policy.setRetainSizeWhenHidden(True)
            f.setSizePolicy(policy)
        # an error never widens the window: the label shrinks, its tooltip has it all
        self.message.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.message.setMinimumWidth(40)
        grid = QGridLayout(self)
        grid.setContentsMargins(0, 0, 0, 0)
        grid.setHorizontalSpacing(8)
        grid.setVerticalSpacing(2)
        rows = (
            (self.segment, _Field("mode", self.mode), _Field("Q", self.frames),
             _Field("law", self.law), self._f_ratio, _Field("translation", self.translation)),
            (self._f_order, self._f_alpha, self._f_nu, self._f_phases),
            (self._f_phase_modes, self._f_phase_laws, _Field("pacing", self.pacing)),
        )
        for i, widgets in enumerate(rows):
            row = QHBoxLayout()
            row.setSpacing(8)  # with a desktop's 10 pt font, several keys' casting fits 1024
            for w in widgets:
                row.addWidget(w)
            if i == 2:
                row.addWidget(self.message, 1)
            else:
                row.addStretch(1)
            grid.addLayout(row, i, 0)
        grid.addWidget(self._f_curve, 0, 1, 3, 1)
        grid.setColumnStretch(0, 1)

        self.mode.activated.connect(self._on_mode)
        self.frames.valueChanged.connect(self._on_frames)
        self.law.activated.connect(self._on_law)
        self.ratio.valueChanged.connect(
            lambda v: self._push(None, ratio=float(v)))
        self.curve.points_edited.connect(
            lambda pts: self._push("Edit the law curve", merge=False, law_points=tuple(pts)))
        self.translation.activated.connect(
            lambda _i: self._push(f"Translation: {self.translation.currentText()}", merge=False,
                                  translation=self.translation.currentData()))
        self.pacing.activated.connect(
            lambda _i: self._push(f"Pacing: {self.pacing.currentText()}", merge=False,
                                  pacing=self.pacing.currentData()))
        self.area.activated.connect(
            lambda _i: self._push(f"Area: {self.area.currentText()}", merge=False,
                                  area=self.area.currentData()))
        self.holes.toggled.connect(self._on_holes)
        self.order.activated.connect(
            lambda _i: self._push(f"Order: {self.order.currentText()}", merge=False,
                                  order=self.order.currentData()))
        self.alpha.activated.connect(
            lambda _i: self._push(f"Use {self.alpha.currentText()}", merge=False,
                                  alpha=self.alpha.currentData()))
        self.nu.valueChanged.connect(lambda v: self._push(None, nu=int(v)))
        self.cutoff.toggled.connect(self._on_cutoff)
        for box in (self.q1, self.q2, self.q3):
            box.valueChanged.connect(self._on_phase)
        self.auto_phases.toggled.connect(self._on_auto_phases)
        for combo in self.phase_modes:
            combo.activated.connect(self._on_phase_modes)
        for combo in self.phase_laws:
            combo.activated.connect(self._on_phase_laws)

        document.settings_changed.connect(self._on_settings_changed)
        document.keys_changed.connect(self._show_segment)
        document.current_key_changed.connect(self._show_segment)
        for signal in (document.keys_changed, document.key_shape_changed,
                       document.document_reset):
            signal.connect(self._show_holes)
        self._on_settings_changed()

    def show_message(self, text: str) -> None:
        """Say ``text`` on the message line (a refusal; cleared by the next change)."""
        self.message.setText(text)
        self.message.setToolTip(text)

    def _show_segment(self, *_args) -> None:
        doc = self.document
        many = doc.key_count() > 2 or doc.loop
        self.segment.setVisible(many)
        self.segment.setText(doc.segment_name(doc.current_segment) if many else "")

    def _show_holes(self, *_args) -> None:
        """The "holes ride" box is enabled where some key has a hole (without one it
        changes nothing, docs/math.md §14); its setting is kept either way."""
        has = any(any(k.holes) for k in self.document.keyframes.keys)
        self.holes.setEnabled(has)
        self.holes.setToolTip(HOLES_TIP if has else HOLES_TIP + " (No key of this "
                              "animation has a hole.)")

    # -- commands -----------------------------------------------------------------
    def _push(self, text: str | None, merge: bool = True, **changes) -> bool:
        doc = self.document
        try:
            new = doc.settings.replace(**changes)
        except SettingsError as exc:
            self.message.setText(str(exc))
            self.message.setToolTip(str(exc))
            self._on_settings_changed(keep_message=True)
            return False
        if new == doc.settings:
            return False
        # one frame budget for every path (io.limits.MAX_SAMPLES, as project files and the CLI)
        n = new.common_n or max(doc.n("start"), doc.n("end"))
        # the whole animation's frames count: this segment's new Q and every other one's
        total = doc.total_frames() - doc.settings.frames + new.frames
        problem = frame_budget_problem(total, n) or (  # auto's own, smaller budget
            frame_budget_problem(new.frames, n, auto=True) if new.mode == "auto" else None)
        if problem:
            self.message.setText(problem)
            self.message.setToolTip(problem)
            self._on_settings_changed(keep_message=True)
            return False
        doc.undo_stack.push(SetSettingsCommand(doc, new, text=text, merge=merge))
        return True

    def _on_mode(self, _index: int) -> None:
        mode = self.mode.currentData()
        self._push(f"Mode: {mode_spec(mode).label}", merge=False, mode=mode)

    def _on_frames(self, value: int) -> None:
        s = self.document.settings
        changes: dict = {"frames": int(value)}
        if s.phases is not None:
            q1, _, q3 = s.phases
            q2 = int(value) - q1 - q3
            # the middle phase takes up the change; past that, back to the Fig. 3 proportion
            changes["phases"] = (q1, q2, q3) if q2 >= 1 else None
        self._push(None, **changes)

    def _on_law(self, _index: int) -> None:
        law = self.law.currentData()
        changes: dict = {"law": law}
        if law == "curve" and self.document.settings.law_points is None:
            changes["law_points"] = DEFAULT_POINTS
        self._push(f"Law: {LAW_LABELS[law]}", merge=False, **changes)

    def _on_holes(self, ride: bool) -> None:
        holes = "relative" if ride else "page"
        self._push(f"Holes: {HOLES_LABELS[holes]}", merge=False, holes=holes)

    def _on_phase(self, _value: int) -> None:
        phases = (self.q1.value(), self.q2.value(), self.q3.value())
        self._push(f"Set Q1/Q2/Q3 to {phases[0]}/{phases[1]}/{phases[2]}", phases=phases,
                   frames=sum(phases))

    def _on_auto_phases(self, auto: bool) -> None:
        s = self.document.settings
        self._push("Phases: Fig. 3 proportion" if auto else "Phases: set by hand", merge=False,
                   phases=None if auto else s.effective_phases())

    def _on_cutoff(self, soft: bool) -> None:
        cutoff = "soft" if soft else "sharp"
        self._push(f"Cut-off: {CUTOFF_LABELS[cutoff]}", merge=False, cutoff=cutoff)

    def _on_phase_modes(self, _index: int) -> None:
        modes = tuple(box.currentData() for box in self.phase_modes)
        self._push(f"Phase modes: {'/'.join(modes)}", merge=False, phase_modes=modes)

    def _on_phase_laws(self, _index: int) -> None:
        chosen = [box.currentData() for box in self.phase_laws]
        law = self.document.settings.law
        laws = None if not any(chosen) else tuple(c or law for c in chosen)
        text = "main law" if laws is None else "/".join(laws)
        self._push(f"Phase laws: {text}", merge=False, phase_laws=laws)

    # -- model → widgets ----------------------------------------------------------
    def _widgets(self) -> list[QWidget]:
        return [self.mode, self.frames, self.law, self.ratio, self.curve, self.translation,
                self.pacing, self.area, self.holes, self.order, self.alpha, self.nu,
                self.cutoff, self.q1, self.q2, self.q3, self.auto_phases, *self.phase_modes,
                *self.phase_laws]

    def _on_settings_changed(self, keep_message: bool = False) -> None:
        s = self.document.settings
        self._show_segment()
        self._show_holes()
        if not keep_message:
            self.message.clear()
            self.message.setToolTip("")
        widgets = self._widgets()
        blocked = [w.blockSignals(True) for w in widgets]
        try:
            _set_combo(self.mode, s.mode)
            self.frames.setValue(s.frames)
            _set_combo(self.law, s.law)
            self.ratio.setValue(s.ratio)
            self.curve.set_points(s.law_points)
            _set_combo(self.translation, s.translation)
            _set_combo(self.pacing, s.pacing)
            _set_combo(self.area, s.area)
            self.holes.setChecked(s.holes == "relative")
            _set_combo(self.order, s.order)
            _set_combo(self.alpha, s.alpha)
            self.nu.setValue(s.nu)
            self.cutoff.setChecked(s.cutoff == "soft")
            try:
                q1, q2, q3 = s.effective_phases()
            except ValueError:
                q1 = q2 = q3 = 1
            self.q1.setValue(q1)
            self.q2.setValue(q2)
            self.q3.setValue(q3)
            self.auto_phases.setChecked(s.phases is None)
            for box, m in zip(self.phase_modes, s.phase_modes, strict=True):
                _set_combo(box, m)
            for i, box in enumerate(self.phase_laws):
                _set_combo(box, "" if s.phase_laws is None else s.phase_laws[i])
        finally:
            for w, b in zip(widgets, blocked, strict=True):
                w.blockSignals(b)
        shown = shown_params(s.mode, s.phase_modes)
        self._f_ratio.setVisible(s.law == "linear")
        self._f_curve.setVisible(s.law == "curve")
        self._f_order.setVisible("order" in shown)
        self._f_alpha.setVisible("alpha" in shown)
        self._f_nu.setVisible("nu" in shown)
        self.cutoff.setVisible("cutoff" in shown)
        for i in (0, 2):  # soft casting's side phases are the heat flow, whatever their mode
            self.phase_modes[i].setEnabled(s.cutoff != "soft")
        self._f_phases.setVisible("phases" in shown)
        self._f_phase_modes.setVisible("phase_modes" in shown)
        self._f_phase_laws.setVisible("phase_laws" in shown)
        self.mode.setToolTip(mode_tooltip(s.mode))
