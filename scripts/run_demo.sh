#!/usr/bin/env bash
# The main job: builds orbifold, then runs the default experiment (a generated bumpy sphere
# embedded onto several orbifolds) and writes results/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/bin/orbifold run experiments/demo.json --out results/demo
echo "pictures: results/demo/*/tile.png and tiling.png; numbers: results/demo/*/summary.json"
