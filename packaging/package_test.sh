#!/usr/bin/env bash
# Smoke-test the PyInstaller build: version, the window offscreen, a headless export.
# Usage: bash packaging/package_test.sh    (after packaging/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

PY="${PY:-.venv/bin/python}"
APP="${APP:-dist/fdstudio/fdstudio}"
WAIT="${WAIT:-8}"  # seconds the window must stay up
if [ ! -x "$APP" ]; then
  echo "package_test.sh: $APP not found; build it first (make package)" >&2
  exit 2
fi
tmp=$(mktemp -d)
app_pid=""
cleanup() {
  if [ -n "$app_pid" ] && kill -0 "$app_pid" 2>/dev/null; then kill "$app_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "package_test.sh: FAIL: $*" >&2; exit 1; }

# 1. The bundle carries its data (icons, guide) where fdstudio.resources looks.
internal="$(dirname "$APP")/_internal"
for f in resources/icons/fdstudio-64.png resources/icons/fdstudio.svg docs/guide.md; do
  [ -f "$internal/$f" ] || fail "the bundle lacks $f"
done
echo "ok: bundled data"
# the windowed program (no console on Windows) beside the console one
gui="$(dirname "$APP")/fdstudio-gui"
[ -x "$gui" ] || [ -x "$gui.exe" ] || fail "the bundle lacks the windowed program fdstudio-gui"
echo "ok: fdstudio-gui"

# 2. --version prints the package version.
want=$("$PY" -c "import fdstudio; print(fdstudio.__version__)")
got=$("$APP" --version 2>&1) || fail "--version exited $?: $got"
case "$got" in *"$want"*) echo "ok: --version → $got" ;; *) fail "--version said '$got', want $want" ;; esac

# 3. The window starts offscreen and stays up (no import error, no missing Qt plugin).
QT_QPA_PLATFORM=offscreen HOME="$tmp/home" XDG_RUNTIME_DIR="$tmp" "$APP" >"$tmp/gui.out" 2>"$tmp/gui.err" &
app_pid=$!
for _ in $(seq "$WAIT"); do
  sleep 1
  if ! kill -0 "$app_pid" 2>/dev/null; then
    wait "$app_pid" && rc=0 || rc=$?
    cat "$tmp/gui.err" >&2
    fail "the window exited early (status $rc)"
  fi
done
kill "$app_pid"
wait "$app_pid" 2>/dev/null || true
app_pid=""
if grep -E "Traceback|could not (load|find) the Qt platform plugin" "$tmp/gui.err" >/dev/null; then
  cat "$tmp/gui.err" >&2
  fail "the window logged an error"
fi
echo "ok: window up offscreen for ${WAIT} s"

# 3b. Under Xvfb with the real xcb platform (when the machine has Xvfb): a window titled
#     "FD Studio" is mapped. Skipped, with the reason, where it cannot run.
xcb="$internal/PySide6/Qt/plugins/platforms/libqxcb.so"
if ! command -v xvfb-run >/dev/null || ! command -v xwininfo >/dev/null; then
  echo "skip: window under Xvfb (xvfb-run or xwininfo missing; apt-get install xvfb x11-utils)"
elif missing=$(ldd "$xcb" 2>/dev/null | awk '/not found/ {print $1}' | sort -u | tr '\n' ' ') \
     && [ -n "$missing" ]; then
  echo "skip: window under Xvfb: Qt's xcb plugin lacks system libraries: $missing(see README)"
else
  APP="$APP" HOME="$tmp/home" XDG_RUNTIME_DIR="$tmp" timeout 60 xvfb-run -a bash -c '
    QT_QPA_PLATFORM=xcb "$APP" >"$0/xcb.out" 2>"$0/xcb.err" & pid=$!
    for _ in $(seq 30); do
      sleep 0.5
      # a top-level window of class ("fdstudio" …) whose title names the app (not the Qt
      # 1×1 leader window, which exists as soon as the QApplication does)
      if xwininfo -root -tree 2>/dev/null \
         | grep -E "\"[^\"]*FD Studio[^\"]*\": \(\"fdstudio\"" | grep -vq " 1x1+"; then
        kill $pid; exit 0
      fi
      kill -0 $pid 2>/dev/null || exit 3
    done
    kill $pid; exit 4' "$tmp" && rc=0 || rc=$?
  case $rc in
    0) echo "ok: window \"FD Studio\" mapped under Xvfb (xcb)" ;;
    3) cat "$tmp/xcb.err" >&2; fail "under Xvfb the app exited before showing its window" ;;
    *) cat "$tmp/xcb.err" >&2; fail "under Xvfb no window titled FD Studio appeared (status $rc)" ;;
  esac
fi

# 4. A headless export with the built binary, checked with numpy.
"$APP" export --start star:5 --end heart --mode hfs --frames 19 -o "$tmp/x.npz" \
  || fail "export exited $?"
"$PY" - "$tmp/x.npz" <<'PYCHECK' || fail "the exported file is wrong"
import sys

import numpy as np

from fdstudio.core import descriptors, preset

with np.load(sys.argv[1], allow_pickle=False) as data:
    frames, spec = data["frames"], data["descriptors"]
assert frames.shape == (20, 64), f"frames have shape {frames.shape}, want (20, 64)"
assert np.iscomplexobj(frames) and np.all(np.isfinite(frames)), "frames not finite complex"
assert spec.shape == (20, 64), f"descriptors have shape {spec.shape}"
assert np.allclose(spec, np.fft.fft(frames, axis=-1) / 64), "descriptors != fft(frames)/N"
# the end shapes are the presets up to a start shift, which keeps every |c(k)|
for q, name in ((0, "star:5"), (19, "heart")):
    ref = np.abs(descriptors(preset(name, 64)))[1:]
    assert np.allclose(np.abs(spec[q])[1:], ref, atol=1e-9), f"frame {q} is not {name}"
print("ok: export frames (20, 64), descriptors = fft(frames)/N, ends are star:5 and heart")
PYCHECK

# 5. info runs too.
"$APP" info heart >"$tmp/info.txt" || fail "info exited $?"
grep -q "64" "$tmp/info.txt" || fail "info heart does not mention N = 64"
echo "ok: info"
echo "package_test.sh: all checks passed"
