"""MorphSettings.cutoff (docs/math.md §8, soft casting): sharp by default and for a dict
without it, validated, round-tripped, and passed to interpolate by mode cast only."""

from __future__ import annotations

import json

import pytest

from fdstudio import core
from fdstudio.core import MODES, MorphSettings, SettingsError


def test_default_sharp_and_old_dicts_read_sharp():
    assert MorphSettings().cutoff == "sharp"
    old = MorphSettings(mode="cast", frames=12, nu=3).to_dict()
    del old["cutoff"]  # a file written before the field existed
    s = MorphSettings.from_dict(json.loads(json.dumps(old)))
    assert s.cutoff == "sharp" and s == MorphSettings(mode="cast", frames=12, nu=3)


@pytest.mark.parametrize("value, shown", [("round", "'round'"), ("", "''"), (1, "1"),
                                          (None, "None"), ("Soft", "'Soft'")])
def test_a_bad_cutoff_is_refused_naming_the_choices(value, shown):
    want = f"unknown cutoff {shown}; choose one of sharp, soft"
    with pytest.raises(SettingsError) as info:
        MorphSettings(mode="cast", cutoff=value)
    assert str(info.value) == want
    with pytest.raises(SettingsError) as info:
        MorphSettings.from_dict({"mode": "cast", "cutoff": value})
    assert str(info.value) == want


def test_round_trip_and_passed_to_casting():
    s = MorphSettings(mode="cast", frames=20, nu=1, cutoff="soft", law="uniform")
    d = json.loads(json.dumps(s.to_dict()))
    assert d["cutoff"] == "soft"
    back = MorphSettings.from_dict(d)
    assert back == s
    opts = back.interpolation_options()
    assert opts["cutoff"] == "soft"
    a, b = core.match_pair(core.preset("star"), core.preset("heart"))
    got = core.interpolate(a, b, 20, "cast", **opts)
    want = core.interpolate(a, b, 20, "cast", law="uniform", nu=1, cutoff="soft",
                            phases=s.effective_phases(), phase_modes=s.phase_modes)
    assert got.tobytes() == want.tobytes()


def test_sharp_passes_nothing_new():
    """Sharp is interpolate's default: today's options, so today's frames."""
    s = MorphSettings(mode="cast", frames=19, nu=6)
    assert "cutoff" not in s.interpolation_options()
    assert s.replace(cutoff="sharp") == s


@pytest.mark.parametrize("mode", [m for m in MODES if m != "cast"])
def test_only_casting_reads_it(mode):
    """Like ν, the field stays with the settings in any mode (so leaving casting and coming
    back keeps it) but only mode cast passes it on."""
    s = MorphSettings(mode="cast", frames=19, cutoff="soft").replace(mode=mode)
    assert s.cutoff == "soft"
    assert "cutoff" not in s.interpolation_options()
    assert s.replace(mode="cast").interpolation_options()["cutoff"] == "soft"
