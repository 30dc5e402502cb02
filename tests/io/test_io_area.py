"""The area setting in project files (docs/math.md §22): written with every segment, a
file written before it reads as "path" with its frames kept, "ramp" round-trips, and a
bad value is refused naming the field."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from fdstudio.core.compound_quality import filled_areas
from fdstudio.io.project import (
    ProjectError,
    load_project,
    save_project,
    state_from_json,
    state_to_json,
)
from fdstudio.resources import resource_path

EXAMPLES = ("fig3-casting", "compound-B-to-8", "letters-S-U-N")


def _example(name: str):
    return load_project(resource_path("examples") / f"{name}.fdstudio")


def _with_area(state, area: str):
    kf = state.keyframes
    segs = tuple(dataclasses.replace(s, settings=s.settings.replace(area=area))
                 for s in kf.segments)
    return dataclasses.replace(state, keyframes=dataclasses.replace(kf, segments=segs))


def _same_frames(a, b) -> bool:
    fa, fb = a.animation().frames(), b.animation().frames()
    return fa.frames.tobytes() == fb.frames.tobytes()


@pytest.mark.parametrize("name", EXAMPLES)
def test_a_file_without_area_reads_as_path_and_keeps_its_frames(name):
    state = _example(name)
    text = (resource_path("examples") / f"{name}.fdstudio").read_text(encoding="utf-8")
    assert '"area"' not in text
    assert all(s.settings.area == "path" for s in state.keyframes.segments)
    obj = json.loads(state_to_json(state))
    assert [seg["settings"]["area"] for seg in obj["segments"]] == \
        ["path"] * len(obj["segments"])
    for seg in obj["segments"]:  # a file of this version written before the field
        del seg["settings"]["area"]
    before = state_from_json(json.dumps(obj))
    assert before.keyframes == state.keyframes
    assert _same_frames(before, state)


@pytest.mark.parametrize("name", EXAMPLES)
def test_a_true_area_round_trips_through_a_file(tmp_path, name):
    state = _with_area(_example(name), "ramp")
    path = tmp_path / f"{name}.fdstudio"
    save_project(path, state)
    assert path.read_text(encoding="utf-8").count('"area": "ramp"') == \
        len(state.keyframes.segments)
    back = load_project(path)
    assert back.keyframes == state.keyframes
    assert _same_frames(back, state)
    got = back.animation().frames()
    plain = _example(name).animation().frames()
    for f in got.key_frames:
        assert got.frames[f].tobytes() == plain.frames[f].tobytes()
    area = filled_areas(got.frames, got.offsets, got.holes)
    plain_area = filled_areas(plain.frames, plain.offsets, plain.holes)
    assert not np.allclose(area, plain_area, rtol=1e-6)


@pytest.mark.parametrize("value, shown", [('"true"', "'true'"), ("1", "1"), ("null", "None")])
def test_a_bad_area_is_refused_naming_the_field(value, shown):
    obj = json.loads(state_to_json(_example("letters-S-U-N")))
    text = json.dumps(obj).replace('"area": "path"', f'"area": {value}', 1)
    with pytest.raises(ProjectError) as info:
        state_from_json(text)
    message = str(info.value)
    assert message.startswith("segments[0].settings: unknown area "), message
    assert shown in message and "path, ramp" in message and "\n" not in message
