#!/usr/bin/env bash
# Installs, builds with warnings as errors, and runs every test (unit and validation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh ci
ctest --preset ci -j 2 --timeout 1200
