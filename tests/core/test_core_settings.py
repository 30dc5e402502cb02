"""MorphSettings.vary_nu: auto only, passed to interpolate for auto, old files keep loading."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fdstudio.core import MODES, MorphSettings, SettingsError, interpolate, preset
from fdstudio.core.auto import choose

OTHER_MODES = [m for m in MODES if m != "auto"]


def test_default_off_and_old_dicts_load():
    assert MorphSettings().vary_nu is False
    old = MorphSettings(mode="auto", frames=12).to_dict()
    del old["vary_nu"]  # a file written before the field existed
    s = MorphSettings.from_dict(json.loads(json.dumps(old)))
    assert s.vary_nu is False and s == MorphSettings(mode="auto", frames=12)


@pytest.mark.parametrize("mode", OTHER_MODES)
def test_refused_for_other_modes(mode):
    with pytest.raises(SettingsError, match=f"vary_nu.*mode 'auto'.*not apply to mode '{mode}'"):
        MorphSettings(mode=mode, vary_nu=True)
    with pytest.raises(SettingsError, match="vary_nu"):
        MorphSettings.from_dict({"mode": mode, "vary_nu": True})
    # off, it is accepted everywhere and not passed on
    opts = MorphSettings(mode=mode, frames=9).interpolation_options()
    assert "vary_nu" not in opts


def test_must_be_a_bool():
    with pytest.raises(SettingsError, match="vary_nu must be true or false"):
        MorphSettings.from_dict({"mode": "auto", "vary_nu": "yes"})
    with pytest.raises(SettingsError, match="vary_nu must be true or false"):
        MorphSettings(mode="auto", vary_nu=1)  # type: ignore[arg-type]


def test_round_trip_and_passed_to_auto():
    s = MorphSettings(mode="auto", frames=12, law="ease", vary_nu=True)
    assert MorphSettings.from_dict(json.loads(json.dumps(s.to_dict()))) == s
    opts = s.interpolation_options()
    assert opts["vary_nu"] is True
    a, b = preset("star:5@64"), preset("heart@64")
    out = interpolate(a, b, s.frames, s.mode, **opts)
    np.testing.assert_array_equal(out, choose(a, b, 12, law="ease", vary_nu=True)[0])


@pytest.mark.parametrize("mode", OTHER_MODES)
def test_leaving_auto_turns_it_off(mode):
    s = MorphSettings(mode="auto", frames=12, vary_nu=True)
    t = s.replace(mode=mode)
    assert t.mode == mode and t.vary_nu is False
    with pytest.raises(SettingsError, match="vary_nu"):
        s.replace(mode=mode, vary_nu=True)
    # staying in auto keeps it
    assert s.replace(frames=13).vary_nu is True
    with pytest.raises(SettingsError, match="unknown mode"):
        s.replace(mode="warp")


@given(st.sampled_from(MODES), st.booleans(), st.integers(3, 40))
@settings(max_examples=40, deadline=None)
def test_valid_exactly_when_auto_or_off(mode, vary, frames):
    ok = mode == "auto" or not vary
    try:
        s = MorphSettings(mode=mode, frames=frames, vary_nu=vary)
    except SettingsError:
        assert not ok
    else:
        assert ok
        assert s.interpolation_options().get("vary_nu", False) == vary
        assert ("vary_nu" in s.interpolation_options()) == (mode == "auto")
