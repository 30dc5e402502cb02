"""The peers of the quality benchmark's judged table: flubber (node) and GSAP's
MorphSVGPlugin (headless Chromium), each asked for its frames at t = q/Q and on the
fine grid t = j/(FINE·Q) (benchmarks/bench_quality.py, issue 25 item 5).

Both get the prepared contours (N vertices each) in page units: the artboard 1000 units
high, y down as in SVG (:func:`to_page`); their frames come back through
:func:`from_page`.

- **flubber 0.4**, in node. A single outline: ``flubber.interpolate(a, b, {string: false,
  maxSegmentLength: false})`` (no bisection, so N stays N). Compound: flubber has no
  matching of its own, so each shape's contours go largest first (by area) and are
  paired in that order, as its ``interpolateAll`` does; when the counts differ, the
  contours past the shorter list's last but one are handed to ``separate`` (one contour
  into several: flubber triangulates it) or ``combine`` (several into one). flubber
  makes every ring run the same way, so its holes are holes under the even-odd rule
  only (the judge's rule); under non-zero they would fill.
- **GSAP MorphSVGPlugin**: one ``<path>`` holding every contour of the start shape,
  ``gsap.to(path, {morphSVG: {shape: end, precision: 4}, ease: "none", paused: true})``
  with its defaults (``shapeIndex: "auto"``, ``map: "size"``, ``type: "linear"``), then
  ``tween.progress(t)`` and the path's ``d`` attribute — the in-between path string —
  at every t (at t = 1 MorphSVG writes the end string as given; the frame in its own
  layout comes from its raw path, ``MorphSVGPlugin.rawPathToString``). Its strings are
  cubic Béziers; :func:`parse_morph_path` reads them (their control points lie on their
  chords: the largest distance is reported) and one frame a pair is read again by FD
  Studio's SVG reader (:func:`fdstudio.io.svg.read_svg_outlines`) as a check.

Times: each tool's own clock (node's ``process.hrtime``, the page's
``performance.now``), median of its repeats after a warm-up; the morph's set-up and
the Q + 1 frames, nothing else.
"""

from __future__ import annotations

import http.server
import json
import re
import shutil
import subprocess
import tempfile
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import shapely

__all__ = ["PAGE", "to_page", "from_page", "flubber_morphs", "gsap_morphs", "browser",
           "parse_morph_path", "reader_check"]

#: Page units per artboard height.
PAGE = 1000.0
#: Decimals of GSAP's path strings (its default 2 is a hundredth of a page unit).
GSAP_PRECISION = 4


def to_page(z: np.ndarray) -> np.ndarray:
    """Box units (y up) to page units (y down), complex."""
    return PAGE * np.conj(np.asarray(z, dtype=complex)) + 1j * PAGE


def from_page(p: np.ndarray) -> np.ndarray:
    """Page units (y down) back to box units (y up), complex."""
    return np.conj((np.asarray(p, dtype=complex) - 1j * PAGE) / PAGE)


def _ring_path(z: np.ndarray) -> str:
    p = to_page(z)
    pts = [f"{v.real:.10g} {v.imag:.10g}" for v in p]
    return "M" + " L".join(pts) + " Z"


def _area(z: np.ndarray) -> float:
    return abs(0.5 * float(np.imag(np.conj(z) * np.roll(z, -1)).sum()))


# ---------------------------------------------------------------------------- flubber

_FLUBBER_SCRIPT = r"""
// flubber's frames of each job at job.times, and its median time for Q + 1 frames (ms).
// Output: a binary file of float64 (x, y) and a JSON index.
const fs = require("fs");
const flubber = require("flubber");
const job = JSON.parse(fs.readFileSync(process.argv[2], "utf8"));
const Q = job.frames;
const one = {string: false, maxSegmentLength: false};
const many = {string: false, maxSegmentLength: false, single: false};
function morpher(a, b) {
  if (a.length === 1 && b.length === 1) {
    const f = flubber.interpolate(a[0], b[0], one);
    return t => [f(t)];
  }
  let fs_ = [];
  if (a.length === b.length) {
    fs_ = flubber.interpolateAll(a, b, many);
  } else {
    const k = Math.min(a.length, b.length) - 1;
    if (k > 0) fs_ = flubber.interpolateAll(a.slice(0, k), b.slice(0, k), many);
    const ra = a.slice(k), rb = b.slice(k);
    fs_ = fs_.concat(ra.length === 1 ? flubber.separate(ra[0], rb, many)
                                     : flubber.combine(ra, rb[0], many));
  }
  return t => fs_.map(f => f(t));
}
function frames(a, b, times) {
  const f = morpher(a, b);
  return times.map(t => f(t));
}
const coarse = [];
for (let q = 0; q <= Q; q++) coarse.push(q / Q);
for (let i = 0; i < Math.min(job.pairs.length, 10); i++) {
  frames(job.pairs[i][0], job.pairs[i][1], coarse);
}
const index = [], chunks = [];
let at = 0;
for (const [a, b] of job.pairs) {
  const ms = [];
  for (let r = 0; r < job.repeats; r++) {
    const t0 = process.hrtime.bigint();
    frames(a, b, coarse);
    ms.push(Number(process.hrtime.bigint() - t0) / 1e6);
  }
  ms.sort((x, y) => x - y);
  const out = frames(a, b, job.times);
  const sizes = out[0].map(ring => ring.length);
  let n = 0;
  for (const fr of out) for (const ring of fr) n += ring.length;
  const buf = new Float64Array(2 * n);
  let k = 0;
  for (const fr of out) {
    for (const ring of fr) {
      for (const [x, y] of ring) { buf[k++] = x; buf[k++] = y; }
    }
  }
  chunks.push(Buffer.from(buf.buffer));
  index.push({ms: ms[ms.length >> 1], sizes, at, count: n});
  at += n;
}
fs.writeFileSync(process.argv[3], Buffer.concat(chunks));
const version = require("flubber/package.json").version;
fs.writeFileSync(process.argv[4], JSON.stringify({version, index}));
"""


def _by_area(contours: Sequence[np.ndarray]) -> list[np.ndarray]:
    return sorted(contours, key=_area, reverse=True)


def flubber_morphs(pairs: Sequence[tuple[Sequence[np.ndarray], Sequence[np.ndarray]]],
                   modules: Path, frames: int, times: Sequence[float], repeats: int = 5
                   ) -> tuple[list[tuple[list[list[np.ndarray]], float]], str]:
    """flubber's frames of each pair (start contours, end contours; box units) at
    ``times``: per pair (frames, each a list of contours in box units; seconds for the
    Q + 1 frames), and flubber's version."""
    node = shutil.which("node")
    if node is None:
        raise RuntimeError("node is not on PATH (apt-get install -y nodejs)")
    script = modules.parent / "flubber_judged.js"
    script.write_text(_FLUBBER_SCRIPT, encoding="utf-8")

    def rings(cs):
        return [np.column_stack([to_page(z).real, to_page(z).imag]).tolist()
                for z in _by_area(cs)]

    with tempfile.TemporaryDirectory() as tmp:
        job, data, meta = Path(tmp) / "job.json", Path(tmp) / "out.bin", Path(tmp) / "out.json"
        job.write_text(json.dumps({"frames": int(frames), "repeats": int(repeats),
                                   "times": [float(t) for t in times],
                                   "pairs": [[rings(a), rings(b)] for a, b in pairs]}),
                       encoding="utf-8")
        subprocess.run([node, str(script), str(job), str(data), str(meta)], check=True)
        info = json.loads(meta.read_text(encoding="utf-8"))
        xy = np.fromfile(data, dtype=np.float64)
    pts = from_page(xy[0::2] + 1j * xy[1::2])
    out = []
    for item in info["index"]:
        flat = pts[item["at"]: item["at"] + item["count"]].reshape(len(times), -1)
        cuts = np.cumsum(item["sizes"])[:-1]
        out.append(([np.split(f, cuts) for f in flat], item["ms"] / 1e3))
    return out, str(info["version"])


# ------------------------------------------------------------------------------- GSAP

_PAGE_HTML = """<!doctype html><html><head><meta charset="utf-8"><title>morph</title></head>
<body><svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><path id="p" d=""/></svg>
<script src="gsap.min.js"></script><script src="MorphSVGPlugin.min.js"></script>
<script>
(async () => {
  try {
    gsap.registerPlugin(MorphSVGPlugin);
    const job = await (await fetch("job.json")).json();
    const el = document.getElementById("p");
    const coarse = [];
    for (let q = 0; q <= job.frames; q++) coarse.push(q / job.frames);
    function morph(a, b, times, keep) {
      el.setAttribute("d", a);
      el.removeAttribute("data-original");
      let raw = null;
      const vars = {shape: b, precision: job.precision};
      if (keep) vars.render = rp => { raw = rp; };
      const tw = gsap.to(el, {morphSVG: vars, duration: 1, ease: "none", paused: true});
      const out = [];
      for (const t of times) {
        tw.progress(t);
        if (keep) out.push(t === 1 ? MorphSVGPlugin.rawPathToString(raw) : el.getAttribute("d"));
        else el.getAttribute("d");
      }
      tw.kill();
      return out;
    }
    for (let i = 0; i < Math.min(job.pairs.length, 10); i++) {
      morph(job.pairs[i][0], job.pairs[i][1], coarse, false);
    }
    for (let i = 0; i < job.pairs.length; i++) {
      const [a, b] = job.pairs[i];
      const ms = [];
      for (let r = 0; r < job.repeats; r++) {
        const t0 = performance.now();
        morph(a, b, coarse, false);
        ms.push(performance.now() - t0);
      }
      ms.sort((x, y) => x - y);
      const frames = morph(a, b, job.times, true);
      const body = JSON.stringify({ms: ms[ms.length >> 1], frames});
      await fetch("pair/" + i, {method: "POST", body});
    }
    await fetch("done", {method: "POST", body: JSON.stringify({version: gsap.version})});
  } catch (e) {
    await fetch("error", {method: "POST", body: String((e && e.stack) || e)});
  }
})();
</script></body></html>
"""

_NUMBERS = re.compile(r"[,\s]+")


def _seg_distance(c: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = b - a
    len2 = np.abs(d) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(len2 > 0, np.real((c - a) * np.conj(d)) / len2, 0.0)
    return np.abs(c - (a + np.clip(t, 0.0, 1.0) * d))


def parse_morph_path(d: str) -> tuple[list[np.ndarray], float, float]:
    """The subpaths of one of MorphSVG's path strings (``M x y C x y x y x y … z``, each
    subpath a chain of cubic Béziers) as polygons of their anchors (page units, complex),
    the largest distance of a control point from its chord, and the largest gap between
    a closed subpath's last anchor and its first (the closing ``z`` drops the last).

    Raises ValueError on anything else."""
    contours, bend, gap = [], 0.0, 0.0
    for part in re.split(r"(?=M)", d.strip()):
        if not part.strip():
            continue
        head, sep, tail = part[1:].partition("C")
        tail = tail.strip()
        closed = tail.endswith(("z", "Z"))
        try:
            p0 = np.array(_NUMBERS.split(head.strip()), dtype=float)
            nums = np.array(_NUMBERS.split(tail.rstrip("zZ").strip()), dtype=float)
        except ValueError:
            sep = ""
        if not sep or p0.size != 2 or nums.size % 6 or not nums.size:
            raise ValueError(f"not a MorphSVG path: {part[:80]!r}")
        c = nums.reshape(-1, 6)
        c1, c2, p1 = (c[:, 0] + 1j * c[:, 1], c[:, 2] + 1j * c[:, 3], c[:, 4] + 1j * c[:, 5])
        start = np.concatenate(([p0[0] + 1j * p0[1]], p1[:-1]))
        bend = max(bend, float(_seg_distance(c1, start, p1).max()),
                   float(_seg_distance(c2, start, p1).max()))
        anchors = np.concatenate((start[:1], p1))
        if closed:
            gap = max(gap, float(abs(anchors[-1] - anchors[0])))
            anchors = anchors[:-1]
        contours.append(anchors)
    if not contours:
        raise ValueError("an empty MorphSVG path")
    return contours, bend, gap


def reader_check(d: str, anchors: Sequence[np.ndarray]) -> float:
    """How far FD Studio's SVG reader puts the outline of path string ``d`` (page units)
    from the anchor polygons :func:`parse_morph_path` read: the largest distance of a
    reader vertex from its polygon (page units; inf when the subpaths do not match)."""
    from fdstudio.io.svg import read_svg_outlines

    svg = ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 2000 1000">'
           f'<path d="{d}"/></svg>').encode()
    got = read_svg_outlines(svg)
    if len(got) != len(anchors):
        return float("inf")
    worst = 0.0
    for o, z in zip(got, anchors, strict=True):
        ring = shapely.LinearRing(np.column_stack([z.real, z.imag]))
        p = np.conj(np.asarray(o.points, dtype=complex))  # the reader's y up back to y down
        worst = max(worst, float(shapely.distance(shapely.points(p.real, p.imag), ring).max()))
    return worst


def browser() -> str | None:
    """Debian's ``chromium`` (or ``chromium-browser``), if installed."""
    return shutil.which("chromium") or shutil.which("chromium-browser")


def gsap_morphs(pairs: Sequence[tuple[Sequence[np.ndarray], Sequence[np.ndarray]]],
                modules: Path, frames: int, times: Sequence[float], repeats: int = 5,
                timeout: float | None = None) -> tuple[list[tuple[list[list[np.ndarray]], float]],
                                                 str, dict[str, Any]]:
    """MorphSVG's frames of each pair at ``times`` in headless Chromium: per pair (frames,
    each a list of contours in box units; seconds for the Q + 1 frames), GSAP's version,
    and checks (the largest control-point bend and closing gap, box units; the largest
    distance of FD Studio's reading of the middle frame from the parsed one). ``timeout``
    (seconds, default 2 minutes and 30 s a pair) ends a run that hangs."""
    if timeout is None:
        timeout = 120.0 + 30.0 * len(pairs)
    chromium = browser()
    if chromium is None:
        raise RuntimeError("chromium is not on PATH (apt-get install -y chromium)")
    dist = modules / "gsap" / "dist"
    job = {"frames": int(frames), "repeats": int(repeats), "precision": GSAP_PRECISION,
           "times": [float(t) for t in times],
           "pairs": [[" ".join(_ring_path(z) for z in a), " ".join(_ring_path(z) for z in b)]
                     for a, b in pairs]}
    files = {"/": _PAGE_HTML.encode(), "/job.json": json.dumps(job).encode(),
             "/gsap.min.js": (dist / "gsap.min.js").read_bytes(),
             "/MorphSVGPlugin.min.js": (dist / "MorphSVGPlugin.min.js").read_bytes()}
    results: dict[int, tuple[list[list[np.ndarray]], float]] = {}
    checks = {"bend": 0.0, "gap": 0.0, "reader": 0.0}
    state: dict[str, Any] = {}
    finished = threading.Event()
    middle = len(times) // 2

    def take(i: int, body: dict[str, Any]) -> None:
        out = []
        for k, d in enumerate(body["frames"]):
            contours, bend, gap = parse_morph_path(d)
            checks["bend"] = max(checks["bend"], bend / PAGE)
            checks["gap"] = max(checks["gap"], gap / PAGE)
            if k == middle:
                checks["reader"] = max(checks["reader"], reader_check(d, contours) / PAGE)
            out.append([from_page(z) for z in contours])
        results[i] = (out, float(body["ms"]) / 1e3)

    class Handler(http.server.BaseHTTPRequestHandler):
        def log_message(self, *args):  # quiet
            pass

        def do_GET(self):
            body = files.get(self.path.split("?")[0])
            if body is None:
                self.send_error(404)
                return
            self.send_response(200)
            kind = "text/html" if self.path == "/" else (
                "application/json" if self.path.endswith(".json") else "text/javascript")
            self.send_header("Content-Type", kind)
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def do_POST(self):
            data = self.rfile.read(int(self.headers.get("Content-Length", 0)))
            try:
                if self.path.startswith("/pair/"):
                    take(int(self.path.rsplit("/", 1)[1]), json.loads(data))
                elif self.path == "/done":
                    state["version"] = json.loads(data)["version"]
                    finished.set()
                else:
                    state["error"] = data.decode("utf-8", "replace")
                    finished.set()
            except Exception as exc:  # a parse failure ends the run with its message
                state["error"] = f"{type(exc).__name__}: {exc}"
                finished.set()
            self.send_response(204)
            self.end_headers()

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    serving = threading.Thread(target=server.serve_forever, daemon=True)
    serving.start()
    with tempfile.TemporaryDirectory() as profile:
        log = Path(profile) / "chromium.log"
        with log.open("wb") as err:
            proc = subprocess.Popen(
                [chromium, "--headless", "--no-sandbox", "--disable-gpu",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-extensions",
                 f"--user-data-dir={profile}/p",
                 f"http://127.0.0.1:{server.server_address[1]}/"],
                stdout=subprocess.DEVNULL, stderr=err)
            try:
                step = 1.0
                waited = 0.0
                while not finished.wait(step):
                    waited += step
                    if proc.poll() is not None or waited > timeout:
                        break
            finally:
                proc.terminate()
                try:
                    proc.wait(20)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait(20)
                server.shutdown()
                server.server_close()
        tail = log.read_text(encoding="utf-8", errors="replace")[-1500:]
    if "error" in state:
        raise RuntimeError(f"GSAP in Chromium: {state['error'][:1500]}")
    if "version" not in state or len(results) != len(pairs):
        raise RuntimeError(f"GSAP in Chromium gave {len(results)} of {len(pairs)} pairs "
                           f"(chromium's log: {tail})")
    return [results[i] for i in range(len(pairs))], str(state["version"]), checks
