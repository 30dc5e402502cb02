#!/usr/bin/env bash
# Install FD Studio's desktop integration for one user (or under PREFIX): the .desktop
# entry, the AppStream metainfo, the icons (hicolor theme) and the .fdstudio MIME type.
# Usage: bash packaging/install-desktop.sh [--prefix DIR] [--exec PATH]
#   --prefix DIR  where share/ goes (default: ~/.local)
#   --exec PATH   the program the menu entry starts (default: dist/fdstudio/fdstudio,
#                 made absolute; use `fdstudio` for a pip-installed command)
set -euo pipefail
cd "$(dirname "$0")/.."

prefix="${HOME}/.local"
exe="$(pwd)/dist/fdstudio/fdstudio"
while [ $# -gt 0 ]; do
  case "$1" in
    --prefix) prefix="$2"; shift 2 ;;
    --exec) exe="$2"; shift 2 ;;
    *) echo "install-desktop.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
id=io.github.fdstudio.FDStudio
share="$prefix/share"
mkdir -p "$share/applications" "$share/metainfo" "$share/mime/packages" \
         "$share/icons/hicolor/scalable/apps"
sed -e "s|^Exec=fdstudio |Exec=$exe |" -e "s|^TryExec=fdstudio$|TryExec=$exe|" \
  "packaging/$id.desktop" >"$share/applications/$id.desktop"
cp "packaging/$id.metainfo.xml" "$share/metainfo/"
cp "packaging/$id.mime.xml" "$share/mime/packages/$id.xml"
cp resources/icons/fdstudio.svg "$share/icons/hicolor/scalable/apps/$id.svg"
for size in 16 32 48 64 128 256 512; do
  dir="$share/icons/hicolor/${size}x${size}/apps"
  mkdir -p "$dir"
  cp "resources/icons/fdstudio-$size.png" "$dir/$id.png"
done
# refresh the caches when the tools are there (harmless when they are not)
command -v update-mime-database >/dev/null && update-mime-database "$share/mime" || true
command -v update-desktop-database >/dev/null && update-desktop-database "$share/applications" || true
command -v gtk-update-icon-cache >/dev/null && gtk-update-icon-cache -q -t "$share/icons/hicolor" || true
echo "install-desktop.sh: installed $id under $share (Exec=$exe)"
