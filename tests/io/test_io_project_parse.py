"""A project's JSON is parsed by orjson where that reads it as json does, by json otherwise.

orjson is the fast path (a 500-contour project: ~0.28 → ~0.07 s, benchmarks/bench_scale.py);
json stays the reader of everything orjson refuses, so every refusal keeps its message, and
of every text holding a whole number of 19 or more digits (orjson reads it as a float).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fdstudio.io.project import ProjectError, read_project
from fdstudio.io.project.schema import _fast_loads, _parse

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "resources" / "examples")
                  .glob("*.fdstudio"))


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_every_example_parses_the_same_on_the_fast_path(path):
    text = path.read_text(encoding="utf-8")
    fast = _fast_loads(text)
    assert fast is not None  # the fast path is taken for what the writer writes
    assert fast[0] == json.loads(text)
    # the same values and the same types (an int stays an int, a float a float)
    assert json.dumps(fast[0]) == json.dumps(json.loads(text))


@pytest.mark.parametrize("text", [
    '{"a": 1234567890123456789}',              # 19 digits: orjson would give a float
    '{"a": [-12345678901234567890123]}',
    '{"a": NaN}', '{"a": Infinity}', '{"a": 1e999}',  # orjson refuses them
    '{"a": "\\ud800"}',                         # a lone surrogate: json reads it
    '{"a": [1, 2,]}', '{"a": 1', '[' * 5000 + ']' * 5000,
])
def test_json_reads_what_orjson_would_read_differently_or_refuse(text):
    assert _fast_loads(text) is None


def test_floats_with_long_fractions_stay_on_the_fast_path():
    text = '{"a": [0.0008311501529342791, -1.2345678901234567e-300, 12345678.125]}'
    assert _fast_loads(text) == (json.loads(text),)


@pytest.mark.parametrize("text, message", [
    ('{"format": "fdstudio", "version": 3, "frame": 1' + "0" * 60 + "}",
     "frame: a whole number of 61 digits is far too large"),
    ('{"format": "fdstudio", "version": NaN}', "NaN"),
    ('{"format": "fdstudio", "version": 3', "truncated"),
])
def test_refusals_keep_their_messages(text, message):
    with pytest.raises(ProjectError, match=message):
        _parse(text)


def test_a_long_whole_number_in_a_project_is_refused_as_before(tmp_path):
    path = EXAMPLES[0]
    data = json.loads(path.read_text(encoding="utf-8"))
    data["frame"] = 10**30
    bad = tmp_path / "bad.fdstudio"
    bad.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(ProjectError, match="frame"):
        read_project(bad)
