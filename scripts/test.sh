#!/usr/bin/env bash
# Installs, builds with warnings as errors, and runs every test (unit and validation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh ci
# The 3D-H kernel must vectorise (AVX-512 here): counted in the object code, not assumed.
if grep -qw avx512f /proc/cpuinfo; then
  cmake --build --preset ci --target mesosph_micro_vec_check
fi
ctest --preset ci -j 2 --timeout 1200
# A minute of libFuzzer on the case-file reader: a crash, a sanitizer report or an exception
# other than CaseError fails the run (the input is kept in build/fuzz/findings/).
bash scripts/fuzz.sh 60
# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset).
bash scripts/asan.sh
