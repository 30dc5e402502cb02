#!/usr/bin/env bash
# Build the one-folder app with PyInstaller: dist/fdstudio/fdstudio (+ its libraries).
# Usage: bash packaging/build.sh        (PY=/path/to/python to use another interpreter)
set -euo pipefail
cd "$(dirname "$0")/.."

PY="${PY:-.venv/bin/python}"
if ! "$PY" -c "import PyInstaller" >/dev/null 2>&1; then
  echo "build.sh: PyInstaller is not installed for $PY; run: $PY -m pip install -e '.[package]'" >&2
  exit 2
fi
[ -f resources/icons/fdstudio-256.png ] \
  || { echo "build.sh: no icons; run: $PY resources/icons/make_icons.py" >&2; exit 2; }
[ -f docs/guide.md ] || { echo "build.sh: docs/guide.md is missing" >&2; exit 2; }

start=$(date +%s)
"$PY" -m PyInstaller --noconfirm --clean --log-level WARN \
  --distpath dist --workpath build/pyinstaller packaging/fdstudio.spec
end=$(date +%s)

size=$(du -sh dist/fdstudio | cut -f1)
echo "build.sh: built dist/fdstudio/fdstudio in $((end - start)) s ($size)"
