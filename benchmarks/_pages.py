"""Time a function against the memory floor in a fixed page regime, in a process of its own.

Writing a large array costs about twice as much onto pages the kernel has just mapped
(it zeroes each one as it is first touched) as onto pages reused from the last call.
glibc's malloc moves between the two on its own — its mmap threshold adapts to the blocks
freed — so a floor of 31 MiB read 1.4 ms or 3.3–4 ms from one run to the next in one
benchmark. Here the regime is fixed with ``mallopt`` in a fresh interpreter, so ours and
the floor are written onto the same kind of pages:

- ``fresh``: every block of 1 MiB or more is mapped when allocated and unmapped when
  freed, so each call writes onto new pages (a sequence computed for the first time);
- ``reused``: blocks up to 32 MiB come from the heap and freed memory is kept, so each
  call writes onto the pages of the one before (a sequence recomputed).

Not part of ``benchmarks/run.py``'s discovery (no ``bench_`` prefix).
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: glibc's mallopt parameters (malloc.h)
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3

REGIMES = {
    "fresh": ((_M_MMAP_THRESHOLD, 1 << 20),),
    "reused": ((_M_MMAP_THRESHOLD, 32 << 20), (_M_TRIM_THRESHOLD, 1 << 30)),
}

#: The flag a benchmark module's ``__main__`` answers with :func:`serve`.
FLAG = "--pages"


def set_regime(regime: str) -> None:
    """Fix glibc's malloc to ``regime`` for the rest of this process."""
    import ctypes

    libc = ctypes.CDLL(None)
    for param, value in REGIMES[regime]:
        if not libc.mallopt(param, value):
            raise OSError(f"mallopt({param}, {value}) refused")


def minor_faults() -> int:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt


def faults_of(fn) -> int:
    """Page faults (minor) of one call of ``fn``."""
    before = minor_faults()
    result = fn()
    faults = minor_faults() - before
    del result
    return faults


def measure(script: str, case: str, regime: str) -> dict | None:
    """Run ``script --pages CASE REGIME`` in a fresh interpreter and return the dict it
    prints as its last line (None where malloc is not glibc's, so the regime cannot be
    fixed)."""
    if platform.libc_ver()[0] != "glibc":
        return None
    done = subprocess.run([sys.executable, script, FLAG, case, regime], capture_output=True,
                          text=True, check=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    return json.loads(done.stdout.strip().splitlines()[-1])


def serve(run_case) -> bool:
    """In a benchmark's ``__main__``: answer ``--pages CASE REGIME`` by fixing the regime,
    then printing ``run_case(CASE)`` (a dict) as JSON. False when not asked."""
    if sys.argv[1:2] != [FLAG]:
        return False
    case, regime = sys.argv[2], sys.argv[3]
    set_regime(regime)
    print(json.dumps(run_case(case)))
    return True
