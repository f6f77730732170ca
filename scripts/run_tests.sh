#!/usr/bin/env bash
# Builds orbifold and runs the whole test suite with ctest. Real-mesh tests use ../shared/meshes
# when it is there (set ORB_SHARED_DIR to point elsewhere) and are skipped otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 900
