#!/usr/bin/env bash
# The main job: installs what is missing, builds colibri, then trims the example
# quadrotor in hover and forward flight, simulates a longitudinal doublet and
# linearizes it (bare airframe and with SAS), writing the results and plots to
# the folder given as the first argument (default: results/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-results}"
"$here/scripts/install_dependencies.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build" --target host_app -j"$(nproc)"
"$here/build/examples/host_app/host_app" --out "$out"
# Debian's python3 carries python3-matplotlib (a pyenv python3 earlier on PATH may not).
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" "$here/scripts/plot_results.py" "$out"
