"""`make screenshots`: every picture in the README and the guide, made afresh.

Runs each screenshot script in its own process (one QApplication each), offscreen
unless a display is set, and lists what it wrote.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "screenshots"

JOBS = [
    ["docs/figures.py"],                                   # the paper's Figs. 1-4
    ["scripts/screenshot_window.py"],                      # window.png
    ["scripts/screenshot_window.py", "--dark", "--out", str(OUT / "window-dark.png")],
    ["scripts/screenshot_window.py", "--out", str(OUT / "window-hidpi.png")],  # QT_SCALE_FACTOR=2
    ["scripts/screenshot_spectrum.py"],                    # spectrum*.png
    ["scripts/screenshot_timeline.py"],                    # timeline*.png, contact-sheet.png
    ["scripts/screenshot_keys.py"],                        # keys-*.png, compound-B-to-8.png
]


def main() -> int:
    env = dict(os.environ)
    if not env.get("DISPLAY"):
        env["QT_QPA_PLATFORM"] = "offscreen"
    OUT.mkdir(parents=True, exist_ok=True)
    before = {p: p.stat().st_mtime for p in OUT.glob("*.png")}
    failed = 0
    for job in JOBS:
        print("→", " ".join(job), flush=True)
        job_env = dict(env, QT_SCALE_FACTOR="2") if "window-hidpi" in " ".join(job) else env
        rc = subprocess.run([sys.executable, *job], cwd=ROOT, env=job_env).returncode
        if rc:
            print(f"  failed with status {rc}", file=sys.stderr)
            failed += 1
    for p in sorted(OUT.glob("*.png")):
        if before.get(p) != p.stat().st_mtime:
            print(f"  wrote {p.relative_to(ROOT)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
