#!/usr/bin/env bash
# Real-document benchmark (issue #13): SVG icons of three Debian icon themes, rendered at
# 256 px wide by `vellum render` (GL and Cairo; one process per file, then batch mode) and by
# rsvg-convert as a peer, all in the same run. Installs what it needs with apt-get (root);
# nothing is committed. Usage:
#   bench/icons/run.sh [--vellum build/bin/vellum] [--rounds 3] [--per-theme 67] [--keep DIR]
# Run it on an otherwise idle machine, at normal priority (nice skews the timing).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
packages=(breeze-icon-theme elementary-xfce-icon-theme suru-icon-theme librsvg2-bin)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi
exec python3 "$here/icons_bench.py" "$@"
