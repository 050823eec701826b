#!/usr/bin/env bash
# The main job: installs what is missing, builds colibri, then runs the colibri
# command-line tool on the example quadrotor (examples/quadrotor/quadrotor.urdf):
# a hover trim, the response to a longitudinal doublet from that trim, and the
# hover linear model with SAS (and, in bare/, without). Results and plots go to
# the folder given as the first argument (default: results/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-results}"
aircraft="$here/examples/quadrotor/quadrotor.urdf"
"$here/scripts/install_dependencies.sh"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$here/build" --target colibri_cli -j"$(nproc)"
colibri="$here/build/bin/colibri"
"$colibri" trim "$aircraft" --hover --out "$out"
"$colibri" simulate "$aircraft" --input lon:doublet:0.05:1:0.5 --duration 6 \
    --output body.airspeed --output rotor1.power --out "$out"
"$colibri" linearize "$aircraft" --output body.climb_rate --output rotor1.thrust --out "$out"
"$colibri" linearize "$aircraft" --bare --output body.climb_rate --output rotor1.thrust \
    --out "$out/bare"
# Debian's python3 carries python3-matplotlib (a pyenv python3 earlier on PATH may not).
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" "$here/scripts/plot_results.py" "$out"
