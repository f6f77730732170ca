#!/usr/bin/env bash
# CI check of sharded sweeps (README "Dataset sweeps"): a small mixed dataset (generated meshes
# plus bad files) swept unsharded and as two shards run by GNU parallel, the shards merged; the
# merged table must equal the unsharded one in every column but `seconds`, and a re-run must
# have nothing left to do.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${ORBIFOLD:-build/bin/orbifold}
command -v parallel > /dev/null || { echo "sweep_shards: GNU parallel missing (scripts/install_deps.sh)"; exit 1; }
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
mkdir -p "$W/data/sub"
"$BIN" generate icosphere -p subdivisions=2 --out "$W/data/sphere.obj"
"$BIN" generate bumpy_blob -p subdivisions=3 --out "$W/data/blob.off"
"$BIN" generate torus --out "$W/data/torus.ply"
"$BIN" generate disk --out "$W/data/sub/disk.obj"
"$BIN" generate annulus --out "$W/data/sub/annulus.obj"
printf 'not a mesh\n' > "$W/data/garbage.off"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n' > "$W/data/nonmanifold.obj"

"$BIN" sweep "$W/data" --group auto --out "$W/all" 2> "$W/all.log"
parallel --will-cite -j 2 "$BIN" sweep "$W/data" --group auto --shard {}/2 --out "$W/shard{}" ::: 1 2 2> "$W/shards.log"
"$BIN" sweep-merge "$W/shard1" "$W/shard2" --out "$W/merged"

python3 - "$W/all/sweep.csv" "$W/merged/sweep.csv" <<'PY'
import csv, sys
def table(path):
    rows = list(csv.reader(open(path, newline="")))
    t = rows[0].index("seconds")
    return [r[:t] + r[t + 1:] for r in rows]
a, b = table(sys.argv[1]), table(sys.argv[2])
if len(a) != 8:  # header + 7 files
    sys.exit(f"sweep_shards: expected 7 rows, found {len(a) - 1}")
if a != b:
    sys.exit("sweep_shards: the merged shards differ from the unsharded sweep")
print(f"sweep_shards: {len(a) - 1} rows, merged shards equal the unsharded table")
PY
"$BIN" sweep "$W/data" --group auto --out "$W/all" 2>&1 | grep -q "7 already done, 0 run now" \
  || { echo "sweep_shards: the re-run had work left"; exit 1; }
echo "sweep_shards: re-run had nothing left to do"
