#!/usr/bin/env bash
# Install FD Studio's desktop integration for one user (or under PREFIX): the .desktop
# entry, the AppStream metainfo, the icons (hicolor theme) and the .fdstudio MIME type.
# The work is done by `fdstudio install-desktop` (fdstudio/desktop.py), which a wheel
# installed with pip or pipx has too; this script runs it from a checkout.
# Usage: bash packaging/install-desktop.sh [--uninstall] [--prefix DIR] [--exec PATH]
#   --uninstall   remove what was installed (`fdstudio uninstall-desktop`)
#   --prefix DIR  where share/ goes (default: $XDG_DATA_HOME, else ~/.local/share)
#   --exec PATH   the program the menu entry starts (default: the fdstudio-gui of the
#                 program that runs the command, see below)
# Which program runs it: `$PYTHON -m fdstudio` with this checkout's code when PYTHON is
# set (a Python with fdstudio's dependencies); else the built bundle
# dist/fdstudio/fdstudio (`make package`; the entry then starts dist/fdstudio/fdstudio-gui);
# else `python3 -m fdstudio` with this checkout's code.
set -euo pipefail
cd "$(dirname "$0")/.."

command=install-desktop
args=()
for arg in "$@"; do
  if [ "$arg" = --uninstall ]; then command=uninstall-desktop; else args+=("$arg"); fi
done
if [ -z "${PYTHON:-}" ] && [ -x dist/fdstudio/fdstudio ]; then
  exec dist/fdstudio/fdstudio "$command" ${args[@]+"${args[@]}"}
fi
export PYTHONPATH="$(pwd)${PYTHONPATH:+:$PYTHONPATH}"
exec "${PYTHON:-python3}" -m fdstudio "$command" ${args[@]+"${args[@]}"}
