#!/usr/bin/env bash
# The TRV-80 example's data files and figures: builds the C++ example program
# (and the motor plugin it needs), runs it into examples/trv80/results/ (or the
# folder given as the first argument) and, if matplotlib is available, turns the
# files into PNG figures there (plot_trv80.py). README.md describes the files.
#
#   examples/trv80/make_figures.sh [OUT_DIR] [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="${1:-$here/results}"
build="${2:-$root/build}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target trv80_example malpica_dc_motor -j2 >/dev/null
"$build/bin/trv80_example" "$out"
# Debian's python3 carries python3-matplotlib (a pyenv python3 earlier on PATH may not).
py=/usr/bin/python3
[ -x "$py" ] || py=python3
if "$py" -c "import matplotlib" 2>/dev/null; then
  "$py" "$here/plot_trv80.py" "$out"
else
  echo "make_figures.sh: matplotlib not found for $py; data files only" >&2
fi
