#!/usr/bin/env bash
# The README's negative-cotan-weight policy table: every policy on every closed genus-0 mesh of
# the shared mesh folder (MANIFEST.tsv, sphere_clean = yes), group 442, automatic marks.
# Usage: scripts/weight_policies.sh [MESH_DIR] [extra orbifold_weight_policies options]
# MESH_DIR defaults to $ORB_SHARED_DIR/meshes, else ../shared/meshes beside the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
DIR=${1:-${ORB_SHARED_DIR:+$ORB_SHARED_DIR/meshes}}
DIR=${DIR:-../shared/meshes}
[ $# -gt 0 ] && shift
[ -f "$DIR/MANIFEST.tsv" ] || { echo "weight_policies.sh: no MANIFEST.tsv in $DIR" >&2; exit 2; }
BUILD_DIR=${BUILD_DIR:-build}
[ -d "$BUILD_DIR" ] || bash scripts/build.sh
cmake --build "$BUILD_DIR" --target orbifold_weight_policies -j "${JOBS:-2}" > /dev/null
mkdir -p results/weight_policies
"$BUILD_DIR/bin/orbifold_weight_policies" --meshes "$DIR" --json results/weight_policies/table.json "$@"
