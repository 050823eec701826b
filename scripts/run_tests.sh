#!/usr/bin/env bash
# Installs what is missing, builds everything with warnings as errors, and runs
# the whole test suite under CTest. With --sanitize, the same in a separate
# build folder with AddressSanitizer and UndefinedBehaviorSanitizer, leaving
# out the tests labelled `slow` and `install`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
extra=()
skip=()
if [ "${1:-}" = "--sanitize" ]; then
  # The tests labelled `slow` (whole-aircraft time marching with individual-
  # blade rotors, about 2 min normally and five times that instrumented) run
  # in the plain pass only, as do those labelled `install` (the package's
  # install and out-of-tree builds: tests/CMakeLists.txt).
  skip=(-LE "slow|install")
  build="$here/build-sanitize"
  extra=(-DCOLIBRI_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOLIBRI_BUILD_BENCHMARKS=OFF)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
"$here/scripts/install_dependencies.sh"
cmake -S "$here" -B "$build" -DCOLIBRI_WARNINGS_AS_ERRORS=ON "${extra[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"$(nproc)" "${skip[@]}"
