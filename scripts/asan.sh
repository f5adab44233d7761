#!/usr/bin/env bash
# Builds a sanitizer preset (warnings as errors) and runs the whole test suite under it: an invalid
# access or undefined behaviour fails the run.
#   bash scripts/asan.sh          the asan preset, part of the test command: ASan and UBSan without
#                                 the checks that cost 5-9x on Eigen's small objects (CMakePresets.json),
#                                 on every test but the long physics runs
#   bash scripts/asan.sh --full   the asan-full preset: every check, on every test, several times slower
set -euo pipefail
cd "$(dirname "$0")/.."
preset=asan
if [[ "${1:-}" == "--full" ]]; then preset=asan-full; fi
cmake --preset "$preset" -DMESOSPH_WERROR=ON >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
# The test command's preset leaves out the long physics runs (the quick stability scenes, Bui 2008,
# the dam break, the coarse multi-scale collapses), which the Release suite runs and checks: under
# the sanitizers they took 880 of the suite's 1260 s (CPU) on a 2-core AMD EPYC.
# Their code runs under the sanitizers in the shorter tests: the geostatic columns (elastic and
# Drucker-Prager), the inclines, the RVE collapses of CheckpointResume in 2D and 3D, `bench cases`,
# the resume commands, clumping, and the unstable run of `bench accuracy`. --full runs them too.
long_runs='^(Stability\.Quick|Bui2008\.|DamBreak\.|MultiscaleCollapse\.)'
if [[ "$preset" == asan ]]; then
  ctest --preset "$preset" -j 2 --timeout 3600 -E "$long_runs"
else
  ctest --preset "$preset" -j 2 --timeout 3600
fi
