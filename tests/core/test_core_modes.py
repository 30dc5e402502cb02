"""The table of modes is the one list every core consumer reads."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from fdstudio.core import MODES, MorphSettings, SettingsError, interpolate, preset
from fdstudio.core.modes import MODE_TABLE, PHASE_MODES, mode_spec

# the module (fdstudio.core re-exports the function under the same name)
interp_module = importlib.import_module("fdstudio.core.sequences")  # the fixed modes


def test_modes_are_the_table_rows():
    assert MODES == tuple(m.name for m in MODE_TABLE)
    assert {"linear", "hfs", "cast", "polar"} <= set(MODES)
    assert PHASE_MODES == tuple(m.name for m in MODE_TABLE if m.casting_phase)
    for m in MODE_TABLE:
        assert mode_spec(m.name) is m
        assert m.label and m.tooltip


def test_every_casting_phase_mode_has_an_engine_function():
    assert set(interp_module._PHASE_SPECTRA) == set(PHASE_MODES)


def test_unknown_mode_names_the_choices():
    with pytest.raises(ValueError, match="choose one of"):
        mode_spec("nope")
    with pytest.raises(ValueError, match="linear"):
        interpolate(preset("circle@16"), preset("star:5@16"), 4, mode="nope")
    with pytest.raises(SettingsError, match="choose one of"):
        MorphSettings(mode="nope")


@pytest.mark.parametrize("mode", PHASE_MODES)
def test_each_phase_mode_runs_a_casting_phase(mode):
    z0, zq = preset("circle@32"), preset("star:5@32")
    out = interpolate(z0, zq, 9, mode="cast", phases=(3, 3, 3), phase_modes=(mode,) * 3)
    assert out.shape == (10, 32)
    np.testing.assert_array_equal(out[0], z0)
    np.testing.assert_array_equal(out[-1], zq)
    MorphSettings(mode="cast", frames=9, phase_modes=(mode,) * 3)


def test_non_phase_modes_are_refused_as_phases():
    z0, zq = preset("circle@32"), preset("star:5@32")
    with pytest.raises(ValueError, match="phase mode"):
        interpolate(z0, zq, 9, mode="cast", phase_modes=("cast", "linear", "hfs"))
    with pytest.raises(SettingsError, match="one of " + ", ".join(PHASE_MODES)):
        MorphSettings(mode="cast", phase_modes=("cast", "linear", "hfs"))


@pytest.mark.parametrize("mode", MODES)
def test_settings_pass_only_the_options_a_mode_reads(mode):
    opts = MorphSettings(mode=mode, frames=9).interpolation_options()
    for name in ("nu", "phases", "phase_modes"):
        assert (name in opts) == (name in mode_spec(mode).params)
    out = interpolate(preset("circle@32"), preset("star:5@32"), 9, mode=mode, **opts)
    assert out.shape == (10, 32)
