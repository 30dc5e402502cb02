"""Crossing frames along a path (docs/math.md §14, "Crossing check").

A *crossing frame* is an in-between in which an edge of some contour properly crosses
another edge — of itself, or of another contour, unless those two contours already meet
in a key (overlapping outers that overlap in the keys do not count). *Properly*: the two
edges cross at one point inside both (each edge has the other's endpoints strictly on
either side of its line); edges that only touch, or overlap along a line, do not count.

Frames are contours laid end to end, ``offsets`` (C + 1 ints) their layout; a contour of a
compound path is a *track* (the same slot in every frame). On a linear path every vertex
moves on a straight line, ``z(s) = z0 + s·(z1 − z0)``, and the test of two edges at ``s``
is four quadratics in ``s``, so the frames where two edges cross are found exactly for any
grid of ``s`` without computing the frames (:func:`linear_crossings`):

1. *Star certificate* (a track on its own): every in-between of a track whose vertices
   keep a strictly increasing angle around the track's moving centroid — each edge's
   ``cross(z_i − c, z_{i+1} − c)`` a quadratic in ``s``, positive on the grid's span, and
   the track winding once — is star-shaped, so it cannot cross itself.
2. *Separation* (two tracks): the moving bounding boxes of two tracks (each side a
   straight line in ``s``) overlap on one interval of ``s`` only; over it a direction
   that separates the two tracks at both ends of a window separates them throughout
   (a vertex moves on a segment, so its projection is between its ends').
3. *Edges*: what is left — tracks without the certificate, pairs of tracks not separated
   — goes edge pair by edge pair: pairs of edges whose boxes over the window overlap (an
   x-sweep), the roots of the four quadratics split the window where the test can
   change, and the grid points in the pieces where two edges cross are tested exactly.

Frames of any mode go frame by frame through the same code (:func:`frame_crossings`: a
frame is a path that does not move).
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import shapely

__all__ = [
    "GRID_FACTOR",
    "key_contacts",
    "linear_crossings",
    "frame_crossings",
]

#: The crossing check's grid: at least this many times finer than a segment's frames
#: (a coarser grid misses folds between frames; docs/math.md §14).
GRID_FACTOR = 8

#: Candidate edge pairs handled at once (bounds memory).
_CHUNK = 1 << 20
#: Halvings of a window in the separation test of two tracks.
_SEPARATION_DEPTH = 3
#: Relative margin of the star certificate (box units squared).
_STAR_MARGIN = 1e-12


def _cross(a, b):
    return a.real * b.imag - a.imag * b.real


def _layout(offsets, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    o = np.asarray(offsets, dtype=np.int64).ravel()
    if o.size < 2 or o[0] != 0 or o[-1] != n or np.any(np.diff(o) < 1):
        raise ValueError(f"offsets must rise from 0 to {n} (the vertices), one or more "
                         "vertices a contour")
    cid = np.repeat(np.arange(o.size - 1), np.diff(o))
    nxt = np.arange(1, n + 1)
    nxt[o[1:] - 1] = o[:-1]
    return o, cid, nxt


def _exempt_codes(exempt, c: int) -> np.ndarray:
    if exempt is None:
        return np.zeros(0, dtype=np.int64)
    e = np.asarray(exempt, dtype=np.int64).reshape(-1, 2)
    lo, hi = np.minimum(e[:, 0], e[:, 1]), np.maximum(e[:, 0], e[:, 1])
    return np.unique(lo * c + hi)


def key_contacts(z0, z1, offsets) -> np.ndarray:
    """Pairs of tracks ``(t, u)``, t < u, whose polygons meet (cross or touch) in either
    key: ``z0`` (frame 0) or ``z1`` (the last frame). A track of zero extent in a key (the
    point a contour without a partner grows from) meets nothing there.

    Returns an int array (K, 2), sorted.
    """
    out = []
    for z in (np.asarray(z0, dtype=complex).ravel(), np.asarray(z1, dtype=complex).ravel()):
        o, cid, _ = _layout(offsets, z.size)
        c = o.size - 1
        if c < 2:
            continue
        starts = o[:-1]
        x0 = np.minimum.reduceat(z.real, starts)
        x1 = np.maximum.reduceat(z.real, starts)
        y0 = np.minimum.reduceat(z.imag, starts)
        y1 = np.maximum.reduceat(z.imag, starts)
        real = ((x1 > x0) | (y1 > y0)) & (np.diff(o) >= 2)
        # only tracks whose boxes meet can meet: most pairs never reach shapely
        cand = list(_box_pairs(x0, x1, y0, y1))
        if not cand:
            continue
        ti = np.concatenate([c_[0] for c_ in cand])
        tj = np.concatenate([c_[1] for c_ in cand])
        keep = real[ti] & real[tj]
        ti, tj = ti[keep], tj[keep]
        if not ti.size:
            continue
        used = np.unique(np.concatenate((ti, tj)))
        # each track closed by its first vertex again: one linestring a track
        sizes = np.diff(o)[used]
        idx, _ = _ragged(o[used], sizes + 1)
        idx = np.where(idx == np.repeat(o[used] + sizes, sizes + 1),
                       np.repeat(o[used], sizes + 1), idx)  # the last: vertex 0 again
        ids = np.repeat(np.arange(used.size), sizes + 1)
        lines = shapely.linestrings(np.stack((z.real[idx], z.imag[idx]), axis=1), indices=ids)
        at = np.searchsorted(used, ti), np.searchsorted(used, tj)
        meet = shapely.intersects(lines[at[0]], lines[at[1]])
        lo, hi = np.minimum(ti, tj)[meet], np.maximum(ti, tj)[meet]
        out.append(np.stack((lo, hi), axis=1))
    if not out:
        return np.zeros((0, 2), dtype=np.int64)
    return np.unique(np.concatenate(out), axis=0).astype(np.int64)


# -- candidate pairs of boxes --------------------------------------------------------------


def _box_pairs(x0, x1, y0, y1, group=None) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """Pairs ``(i, j)``, i ≠ j, each once, of boxes of one group that overlap (edges
    included), in chunks: an x-sweep, every group in its own slot of the sweep axis."""
    n = int(x0.size)
    if n < 2:
        return
    g = np.zeros(n) if group is None else np.asarray(group, dtype=float)
    lo = float(x0.min())
    span = float((x1 - lo).max())
    width = 2.0 * span + 1.0
    # slot keys carry rounding of about ε·groups·width: boxes are widened by far more and
    # the exact test below drops what the widening let in
    pad = 1e-12 * (float(g.max()) + 1.0) * width
    k0 = (x0 - lo) + g * width
    k1 = (x1 - lo) + g * width + pad
    order = np.argsort(k0, kind="stable")
    xs = k0[order]
    end = np.searchsorted(xs, k1[order], side="right")
    counts = np.maximum(end - np.arange(1, n + 1), 0)
    cum = np.cumsum(counts)
    pos = 0
    while pos < n:
        base = int(cum[pos - 1]) if pos else 0
        stop = int(np.searchsorted(cum, base + _CHUNK, side="right"))
        stop = min(max(stop, pos + 1), n)
        c = counts[pos:stop]
        m = int(c.sum())
        if m:
            at = np.repeat(np.arange(pos, stop), c)
            step = np.arange(m) - np.repeat(np.cumsum(c) - c, c)
            i = order[at]
            j = order[at + 1 + step]
            keep = ((g[i] == g[j]) & (x0[i] <= x1[j]) & (x0[j] <= x1[i])
                    & (y0[i] <= y1[j]) & (y0[j] <= y1[i]))
            if keep.any():
                yield i[keep], j[keep]
        pos = stop


# -- the exact test of two moving edges ----------------------------------------------------


def _quadratics(w0, dw, nxt, ei, ej) -> np.ndarray:
    """Coefficients (M, 4, 3) of the four orientations of edges ``ei`` and ``ej`` as
    polynomials in s: ``o(s) = c0 + c1·s + c2·s²``."""
    a, da = w0[ei], dw[ei]
    a2, da2 = w0[nxt[ei]], dw[nxt[ei]]
    b, db = w0[ej], dw[ej]
    b2, db2 = w0[nxt[ej]], dw[nxt[ej]]
    out = np.empty((ei.size, 4, 3))
    for k, (u0, du, v0, dv) in enumerate((
            (a2 - a, da2 - da, b - a, db - da),
            (a2 - a, da2 - da, b2 - a, db2 - da),
            (b2 - b, db2 - db, a - b, da - db),
            (b2 - b, db2 - db, a2 - b, da2 - db))):
        out[:, k, 0] = _cross(u0, v0)
        out[:, k, 1] = _cross(u0, dv) + _cross(du, v0)
        out[:, k, 2] = _cross(du, dv)
    return out


def _proper(o: np.ndarray) -> np.ndarray:
    """The crossing test on orientations (..., 4): each edge has the other's endpoints
    strictly on either side of its line."""
    return (o[..., 0] * o[..., 1] < 0) & (o[..., 2] * o[..., 3] < 0)


def _at(coef: np.ndarray, s: np.ndarray) -> np.ndarray:
    return coef[..., 0] + s[..., None] * (coef[..., 1] + s[..., None] * coef[..., 2])


def _roots(coef: np.ndarray) -> np.ndarray:
    """Real roots (…, 2) of ``c0 + c1·s + c2·s²`` (NaN where there are none)."""
    c0, c1, c2 = coef[..., 0], coef[..., 1], coef[..., 2]
    scale = np.maximum(np.maximum(np.abs(c0), np.abs(c1)), np.abs(c2))
    out = np.full(c0.shape + (2,), np.nan)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        quad = np.abs(c2) > 1e-14 * scale
        disc = c1 * c1 - 4.0 * c2 * c0
        sq = np.sqrt(np.where(quad & (disc >= 0), disc, np.nan))
        q = -0.5 * (c1 + np.where(c1 >= 0, sq, -sq))
        out[..., 0] = np.where(quad, q / c2, np.where(c1 != 0, -c0 / c1, np.nan))
        out[..., 1] = np.where(quad, c0 / q, np.nan)
    return out


def _mark(coef: np.ndarray, lo: np.ndarray, hi: np.ndarray, s: np.ndarray,
          hits: np.ndarray) -> None:
    """Set ``hits[k]`` for every grid point ``s[k]`` in ``[lo, hi]`` at which a pair of
    edges (their orientation polynomials ``coef``) properly crosses.

    The roots of the four polynomials split each pair's window into pieces on which the
    test cannot change; the grid points of the pieces where it holds (and their
    neighbours, against rounding at a root) are tested exactly."""
    m = coef.shape[0]
    if not m:
        return
    r = _roots(coef).reshape(m, 8)
    inside = (r > lo[:, None]) & (r < hi[:, None])
    r = np.where(inside, r, hi[:, None])
    bp = np.sort(np.concatenate((lo[:, None], r, hi[:, None]), axis=1), axis=1)
    mid = 0.5 * (bp[:, :-1] + bp[:, 1:])
    ok = _proper(_at(coef[:, None, :, :], mid)) & (bp[:, 1:] > bp[:, :-1])
    ok[:, 0] |= _proper(_at(coef, lo))  # a window's single grid point, or a piece of width 0
    pi, pk = np.nonzero(ok)
    if not pi.size:
        return
    g_lo = np.searchsorted(s, lo[pi], side="left")
    g_hi = np.searchsorted(s, hi[pi], side="right")
    first = np.maximum(np.searchsorted(s, bp[pi, pk], side="left") - 1, g_lo)
    last = np.minimum(np.searchsorted(s, bp[pi, pk + 1], side="right") + 1, g_hi)
    count = np.maximum(last - first, 0)
    total = int(count.sum())
    if not total:
        return
    which = np.repeat(pi, count)
    k = np.repeat(first - np.cumsum(count) + count, count) + np.arange(total)
    hit = _proper(_at(coef[which], s[k]))
    hits[k[hit]] = True


# -- tracks -------------------------------------------------------------------------------


def _centres(x: np.ndarray, y: np.ndarray, o: np.ndarray, nxt: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray]:
    """Area centroid of each track (the vertex mean where the area is ~0), as x and y."""
    sizes = np.diff(o)
    starts = o[:-1]
    xn, yn = x[nxt], y[nxt]
    cr = x * yn - xn * y
    a2 = np.add.reduceat(cr, starts)
    mx = np.add.reduceat((x + xn) * cr, starts)
    my = np.add.reduceat((y + yn) * cr, starts)
    ex, ey = np.add.reduceat(x, starts) / sizes, np.add.reduceat(y, starts) / sizes
    spread = (np.maximum.reduceat(np.abs(x - np.repeat(ex, sizes)), starts)
              + np.maximum.reduceat(np.abs(y - np.repeat(ey, sizes)), starts)) ** 2
    flat = np.abs(a2) <= 1e-9 * np.maximum(spread, 1e-300)
    den = np.where(flat, 1.0, 3.0 * a2)
    return np.where(flat, ex, mx / den), np.where(flat, ey, my / den)


def _quad_min(c0, c1, c2, lo, hi):
    """Least value of ``c0 + c1·s + c2·s²`` on ``[lo, hi]``."""
    out = np.minimum(c0 + lo * (c1 + lo * c2), c0 + hi * (c1 + hi * c2))
    inner = c2 > 0
    if inner.any():
        v = np.where(inner, -c1 / np.where(inner, 2.0 * c2, 1.0), lo)
        inner &= (v > lo) & (v < hi)
        out = np.where(inner, np.minimum(out, c0 + v * (c1 + v * c2)), out)
    return out


def _star_certified(w0, dw, o, cid, nxt, lo: float, hi: float) -> np.ndarray:
    """Tracks that are star-shaped about their moving centroid at every s in [lo, hi]
    (so none of their in-betweens crosses itself), per track.

    With ``r_i(s) = z_i(s) − c(s)`` (both moving on lines), ``cross(r_i, r_{i+1})`` is a
    quadratic in s; where every edge's is of the track's sign throughout and the track
    winds once around c (one edge crosses the ray from c along +x, at s = lo), each edge
    keeps its own sector of angles around c: no two edges meet."""
    sizes = np.diff(o)
    starts = o[:-1]
    x0, y0 = w0.real.copy(), w0.imag.copy()
    dx, dy = dw.real.copy(), dw.imag.copy()
    cx0, cy0 = _centres(x0, y0, o, nxt)
    cx1, cy1 = _centres(x0 + dx, y0 + dy, o, nxt)
    ax, ay = x0 - cx0[cid], y0 - cy0[cid]
    dax, day = dx - (cx1 - cx0)[cid], dy - (cy1 - cy0)[cid]
    bx, by, dbx, dby = ax[nxt], ay[nxt], dax[nxt], day[nxt]
    q0 = ax * by - ay * bx
    q1 = ax * dby - ay * dbx + dax * by - day * bx
    q2 = dax * dby - day * dbx
    # the sign of each track: that of its area around c at s = lo
    at = q0 + lo * (q1 + lo * q2)
    sign = np.sign(np.add.reduceat(at, starts))
    sg = sign[cid]
    least = _quad_min(sg * q0, sg * q1, sg * q2, lo, hi)
    reach = np.maximum(np.abs(ax) + np.abs(ay), np.abs(ax + dax) + np.abs(ay + day))
    tol = _STAR_MARGIN * np.repeat(np.maximum.reduceat(reach, starts) ** 2, sizes)
    edge_ok = least > tol
    # winding once: of the edges (each turning the track's way), one crosses the ray
    rx, ry = ax + lo * dax, ay + lo * day
    rnx, rny = rx[nxt], ry[nxt]
    up = (ry < 0) & (rny >= 0)
    down = (ry >= 0) & (rny < 0)
    on_ray = np.where(up | down, rx * (rny - ry) - ry * (rnx - rx), 0.0)
    # the edge meets y = 0 at x = rx − ry·(rnx − rx)/(rny − ry) > 0, i.e. on_ray·dir > 0
    hits = ((up & (on_ray > 0)) | (down & (on_ray < 0))).astype(np.int64)
    once = np.add.reduceat(hits, starts) == 1
    ok = np.logical_and.reduceat(edge_ok, starts) & once & (sign != 0)
    return ok | (sizes <= 3)


def _ragged(starts: np.ndarray, sizes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices ``starts[k] … starts[k] + sizes[k] − 1`` of every k, laid end to end, and
    where each run begins."""
    total = int(sizes.sum())
    first = np.cumsum(sizes) - sizes
    return np.repeat(starts - first, sizes) + np.arange(total), first


def _extent(w0, dw, o, tracks, s, d, sign: float) -> np.ndarray:
    """``max sign·(z · d)`` over each track's vertices at its own ``s``."""
    sizes = np.diff(o)[tracks]
    idx, first = _ragged(o[tracks], sizes)
    p = (w0[idx] + np.repeat(s, sizes) * dw[idx]) * np.repeat(np.conj(d), sizes)
    return np.maximum.reduceat(sign * p.real, first)


def _apart(w0, dw, o, t, u, a, b) -> np.ndarray:
    """Whether one direction separates tracks t and u at both s = a and s = b, and so
    throughout [a, b] (each vertex moves on a segment: its projection lies between its
    projections at a and b). The direction: between their vertex means at the middle."""
    if not t.size:
        return np.zeros(0, dtype=bool)
    sizes = np.diff(o)
    m0 = np.add.reduceat(w0, o[:-1]) / sizes
    md = np.add.reduceat(dw, o[:-1]) / sizes
    mid = 0.5 * (a + b)
    d = (m0[u] + mid * md[u]) - (m0[t] + mid * md[t])
    out = np.abs(d) > 0
    d = np.where(out, d, 1.0)
    for s_ in (a, b):
        out &= _extent(w0, dw, o, t, s_, d, 1.0) < -_extent(w0, dw, o, u, s_, d, -1.0)
    return out


def _pair_candidates(w0, dw, o, lo: float, hi: float, exempt: np.ndarray):
    """Pairs of tracks that may cross each other, each with the interval [a, b] of s in
    which their moving boxes overlap (each side a line in s): ``(t, u, a, b)`` arrays,
    the pairs whose boxes overlap most first."""
    c = o.size - 1
    none = (np.zeros(0, dtype=np.int64),) * 2 + (np.zeros(0),) * 2
    if c < 2:
        return none
    starts = o[:-1]
    w1 = w0 + dw
    ends = []  # per side of the box: its value at s = 0 and s = 1 (a line in s between)
    for fn, part in ((np.minimum, "real"), (np.maximum, "real"),
                     (np.minimum, "imag"), (np.maximum, "imag")):
        ends.append((fn.reduceat(getattr(w0, part), starts),
                     fn.reduceat(getattr(w1, part), starts)))

    def at(k, s):
        v0, v1 = ends[k]
        return v0 + s * (v1 - v0)

    swept = [np.minimum(at(k, lo), at(k, hi)) if k % 2 == 0 else
             np.maximum(at(k, lo), at(k, hi)) for k in range(4)]
    ts, us = [], []
    for i, j in _box_pairs(swept[0], swept[1], swept[2], swept[3]):
        ts.append(np.minimum(i, j))
        us.append(np.maximum(i, j))
    if not ts:
        return none
    t, u = np.concatenate(ts), np.concatenate(us)
    if exempt.size:
        keep = ~np.isin(t * c + u, exempt)
        t, u = t[keep], u[keep]
    # where the moving boxes overlap: four inequalities f0 + s·f1 <= 0
    a = np.full(t.size, lo)
    b = np.full(t.size, hi)
    for low, high, p, q in ((0, 1, t, u), (0, 1, u, t), (2, 3, t, u), (2, 3, u, t)):
        f0 = ends[low][0][p] - ends[high][0][q]
        f1 = (ends[low][1][p] - ends[high][1][q]) - f0
        with np.errstate(divide="ignore", invalid="ignore"):
            root = -f0 / f1
        b = np.where(f1 > 0, np.minimum(b, root), b)
        a = np.where(f1 < 0, np.maximum(a, root), a)
        b = np.where((f1 == 0) & (f0 > 0), -np.inf, b)
    keep = a <= b
    t, u, a, b = t[keep], u[keep], a[keep], b[keep]
    # how deep the two moving boxes overlap halfway through their interval (the share of
    # the smaller box): the deepest first, where a crossing is likeliest
    m = 0.5 * (a + b)
    bt = [ends[k][0][t] + m * (ends[k][1][t] - ends[k][0][t]) for k in range(4)]
    bu = [ends[k][0][u] + m * (ends[k][1][u] - ends[k][0][u]) for k in range(4)]
    w = np.maximum(np.minimum(bt[1], bu[1]) - np.maximum(bt[0], bu[0]), 0.0)
    h = np.maximum(np.minimum(bt[3], bu[3]) - np.maximum(bt[2], bu[2]), 0.0)
    small = np.minimum((bt[1] - bt[0]) * (bt[3] - bt[2]), (bu[1] - bu[0]) * (bu[3] - bu[2]))
    with np.errstate(divide="ignore", invalid="ignore"):
        depth = np.where(small > 0, w * h / small, 0.0)
    order = np.argsort(-depth, kind="stable")
    return t[order], u[order], a[order], b[order]


def _separate(w0, dw, o, t, u, a, b):
    """The windows of [a, b] (halved up to :data:`_SEPARATION_DEPTH` times) in which no
    direction was found to separate tracks t and u: ``(t, u, a, b)`` arrays."""
    out_t, out_u, out_a, out_b = [], [], [], []
    for depth in range(_SEPARATION_DEPTH + 1):
        if not t.size:
            break
        near = ~_apart(w0, dw, o, t, u, a, b)
        t, u, a, b = t[near], u[near], a[near], b[near]
        if depth == _SEPARATION_DEPTH:
            out_t.append(t)
            out_u.append(u)
            out_a.append(a)
            out_b.append(b)
            break
        m = 0.5 * (a + b)
        t, u = np.concatenate((t, t)), np.concatenate((u, u))
        a, b = np.concatenate((a, m)), np.concatenate((m, b))
    if not out_t:
        return (np.zeros(0, dtype=np.int64),) * 2 + (np.zeros(0),) * 2
    return (np.concatenate(out_t), np.concatenate(out_u), np.concatenate(out_a),
            np.concatenate(out_b))


def _edge_boxes(w0, dw, e, nxt, ga, gb):
    """Boxes of edges ``e`` over their windows [ga, gb] (both ends at both times)."""
    p0, d0, p1, d1 = w0[e], dw[e], w0[nxt[e]], dw[nxt[e]]
    pts = np.stack((p0 + ga * d0, p0 + gb * d0, p1 + ga * d1, p1 + gb * d1))
    return (pts.real.min(axis=0), pts.real.max(axis=0), pts.imag.min(axis=0),
            pts.imag.max(axis=0))


def _edge_items(w0, dw, o, nxt, t, u, a, b, s, hits) -> None:
    """Edge pairs of the items (track t with itself, or with track u) over their
    windows [a, b]: candidates by boxes, then the exact test (:func:`_mark`)."""
    sizes = np.diff(o)
    alone = t == u
    e_t, first_t = _ragged(o[t], sizes[t])
    g_t = np.repeat(np.arange(t.size), sizes[t])
    bt = _edge_boxes(w0, dw, e_t, nxt, a[g_t], b[g_t])
    two = np.flatnonzero(~alone)
    if two.size:
        e_u, first_u = _ragged(o[u[two]], sizes[u[two]])
        g_u = np.repeat(two, sizes[u[two]])
        bu = _edge_boxes(w0, dw, e_u, nxt, a[g_u], b[g_u])
        # an edge can only cross the other track where it enters that track's box over
        # the window: the other edges drop out before the sweep
        box_t = [np.minimum.reduceat(bt[0], first_t), np.maximum.reduceat(bt[1], first_t),
                 np.minimum.reduceat(bt[2], first_t), np.maximum.reduceat(bt[3], first_t)]
        box_u = [np.zeros(t.size) for _ in range(4)]
        box_u[0][two] = np.minimum.reduceat(bu[0], first_u)
        box_u[1][two] = np.maximum.reduceat(bu[1], first_u)
        box_u[2][two] = np.minimum.reduceat(bu[2], first_u)
        box_u[3][two] = np.maximum.reduceat(bu[3], first_u)

        def meets(bx, other, gg):
            return ((bx[0] <= other[1][gg]) & (other[0][gg] <= bx[1])
                    & (bx[2] <= other[3][gg]) & (other[2][gg] <= bx[3]))

        keep_t = alone[g_t] | meets(bt, box_u, g_t)
        keep_u = meets(bu, box_t, g_u)
        e = np.concatenate((e_t[keep_t], e_u[keep_u]))
        g = np.concatenate((g_t[keep_t], g_u[keep_u]))
        side = np.concatenate((np.zeros(int(keep_t.sum()), dtype=bool),
                               np.ones(int(keep_u.sum()), dtype=bool)))
        boxes = [np.concatenate((bt[k][keep_t], bu[k][keep_u])) for k in range(4)]
    else:
        e, g, side, boxes = e_t, g_t, np.zeros(e_t.size, dtype=bool), list(bt)
    for i, j in _box_pairs(boxes[0], boxes[1], boxes[2], boxes[3], g):
        ei, ej = e[i], e[j]
        item = g[i]
        keep = np.where(alone[item], (ej != nxt[ei]) & (ei != nxt[ej]), side[i] != side[j])
        ei, ej, item = ei[keep], ej[keep], item[keep]
        if ei.size:
            _mark(_quadratics(w0, dw, nxt, ei, ej), a[item], b[item], s, hits)


def linear_crossings(z0, z1, offsets, s, exempt=None, stop: int | None = None) -> np.ndarray:
    """Which frames of the linear path ``z(s) = z0 + s·(z1 − z0)`` have a crossing.

    Parameters
    ----------
    z0, z1 : the two ends (N,) complex, contours laid end to end as ``offsets`` says.
    offsets : C + 1 ints.
    s : the frames' progress, non-decreasing in [0, 1] (e.g. ``k / (8·Q)``, k = 1 … 8Q − 1,
        the in-betweens of the grid of the crossing check).
    exempt : pairs of contours ``(t, u)`` whose crossings do not count (those that meet in
        a key: :func:`key_contacts`).
    stop : stop once more than this many frames are known to cross (the result then
        holds at least ``stop + 1`` of them, not necessarily all).

    Returns
    -------
    bool array, one a value of ``s``: that frame has a proper crossing (within a contour,
    or between two contours not exempt).
    """
    z0 = np.asarray(z0, dtype=complex).ravel()
    z1 = np.asarray(z1, dtype=complex).ravel()
    if z0.shape != z1.shape:
        raise ValueError(f"the two ends have {z0.size} and {z1.size} vertices")
    s = np.asarray(s, dtype=float).ravel()
    hits = np.zeros(s.size, dtype=bool)
    if not s.size or z0.size < 2:
        return hits
    if not (np.isfinite(s).all() and s[0] >= 0 and s[-1] <= 1 and np.all(np.diff(s) >= 0)):
        raise ValueError("s must be non-decreasing values in [0, 1]")
    if not (np.isfinite(z0).all() and np.isfinite(z1).all()):
        raise ValueError("the path's vertices must be finite")
    o, cid, nxt = _layout(offsets, z0.size)
    both = np.concatenate((z0, z1))
    bx0, bx1 = float(both.real.min()), float(both.real.max())
    by0, by1 = float(both.imag.min()), float(both.imag.max())
    size = max(bx1 - bx0, by1 - by0)
    size = size if size > 0 else 1.0
    centre = complex(0.5 * (bx0 + bx1), 0.5 * (by0 + by1))
    w0 = (z0 - centre) / size
    dw = (z1 - centre) / size - w0
    lo, hi = float(s[0]), float(s[-1])
    codes = _exempt_codes(exempt, o.size - 1)
    alone = np.flatnonzero(~_star_certified(w0, dw, o, cid, nxt, lo, hi))
    pt, pu, pa, pb = _pair_candidates(w0, dw, o, lo, hi, codes)
    limit = np.inf if stop is None else int(stop)
    sizes = np.diff(o)

    def run(t, u, a, b, batch: int) -> bool:
        """Edge pairs of these items, a batch at a time; True once past ``limit``."""
        cum = np.cumsum(sizes[t] + np.where(t == u, 0, sizes[u]))
        start = 0
        while start < t.size:
            base = int(cum[start - 1]) if start else 0
            end = max(int(np.searchsorted(cum, base + batch, side="right")), start + 1)
            batch = min(batch * 4, 1 << 17)
            # items whose every grid point crosses already can add nothing
            done = np.concatenate(([0], np.cumsum(~hits)))
            sel = np.arange(start, end)
            sel = sel[(done[np.searchsorted(s, b[sel], side="right")]
                       - done[np.searchsorted(s, a[sel], side="left")]) > 0]
            if sel.size:
                _edge_items(w0, dw, o, nxt, t[sel], u[sel], a[sel], b[sel], s, hits)
            if hits.sum() > limit:
                return True
            start = end
        return False

    # when a few crossing frames are enough (the check's "does it cross at all"), small
    # batches first, the likeliest pairs first; growing to bound the per-call overhead
    first = 1 << (10 if stop is not None else 17)
    pos, chunk = 0, (16 if stop is not None else max(int(pt.size), 1))
    while pos < pt.size:
        sl = slice(pos, pos + chunk)
        pos += chunk
        chunk *= 4
        wt, wu, wa, wb = _separate(w0, dw, o, pt[sl], pu[sl], pa[sl], pb[sl])
        if run(wt, wu, wa, wb, first):
            return hits
    run(alone, alone, np.full(alone.size, lo), np.full(alone.size, hi), first)
    return hits


def frame_crossings(frames, offsets, exempt=None) -> np.ndarray:
    """Which of ``frames`` (F, N) have a crossing (as :func:`linear_crossings`: proper,
    within a contour or between two contours not ``exempt``), frame by frame."""
    z = np.asarray(frames, dtype=complex)
    if z.ndim == 1:
        z = z[None, :]
    out = np.zeros(z.shape[0], dtype=bool)
    for f in range(z.shape[0]):
        out[f] = linear_crossings(z[f], z[f], offsets, [0.0], exempt)[0]
    return out
