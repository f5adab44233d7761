#!/usr/bin/env bash
# Builds a sanitizer preset (warnings as errors) and runs the whole test suite under it: an invalid
# access or undefined behaviour fails the run.
#   bash scripts/asan.sh          the asan preset, part of the test command: ASan and UBSan without
#                                 the checks that cost 5-9x on Eigen's small objects (CMakePresets.json)
#   bash scripts/asan.sh --full   the asan-full preset: every check, several times slower
set -euo pipefail
cd "$(dirname "$0")/.."
preset=asan
if [[ "${1:-}" == "--full" ]]; then preset=asan-full; fi
cmake --preset "$preset" -DMESOSPH_WERROR=ON >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j 2 --timeout 3600
