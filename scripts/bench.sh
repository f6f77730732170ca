#!/usr/bin/env bash
# Builds orbifold (Release) and runs the benchmark suite: noisy icospheres of 10K, 40K, 160K and 650K
# vertices (2.6M with --large) and the largest sphere meshes of the shared mesh folder, if present.
# Markdown tables go to stdout, the JSON record to results/bench/bench-<date>.json.
#
#   scripts/bench.sh [--large] [--quick] [--repeat N] [--no-study] [--no-cgal] [--with-cgal] [--deps]
#                    [--no-e2e] [--e2e-only] [-- extra orbifold_bench arguments]
#   --large      also 2.6M vertices (needs several GB of memory; no solver study at that size)
#   --quick      icospheres 10K and 40K only, no shared meshes (for checking the setup)
#   --repeat N   run each pipeline N times and keep the fastest (default 1)
#   --no-study   skip the solver study (alternative assemblies / orderings; the slowest part)
#   --no-cgal    do not run the CGAL peer even if it was built
#   --with-cgal  install Debian's libcgal-dev (optional, header-only) so the CGAL peer gets built
#   --deps       run scripts/install_deps.sh first
#   --no-e2e     skip the end-to-end table (orbifold_e2e_bench: the whole `orbifold embed` process
#                against the CGAL peer's process on the same mesh files and cones)
#   --e2e-only   only the end-to-end table (no stage bench)
# Environment: BUILD_DIR (default build), JOBS (default 2), GROUP (default 442),
#              ORB_SHARED_DIR (default <repo>/../shared; meshes are read from its meshes/ folder).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$REPO"
BUILD_DIR="${BUILD_DIR:-build}"
JOBS="${JOBS:-2}"
GROUP="${GROUP:-442}"
SHARED="${ORB_SHARED_DIR:-$REPO/../shared}"

large=0 quick=0 repeat=1 study=1 cgal=1 with_cgal=0 deps=0 e2e=1 stages=1
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --large) large=1 ;;
    --quick) quick=1 ;;
    --repeat) shift; repeat="$1" ;;
    --no-study) study=0 ;;
    --no-cgal) cgal=0 ;;
    --with-cgal) with_cgal=1 ;;
    --deps) deps=1 ;;
    --no-e2e) e2e=0 ;;
    --e2e-only) stages=0 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done

if [ "$deps" = 1 ]; then scripts/install_deps.sh; fi
if [ "$with_cgal" = 1 ] && ! dpkg-query -W -f='${Status}' libcgal-dev 2>/dev/null | grep -q "install ok installed"; then
  # Optional peer only; not part of the default dependencies.
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends libcgal-dev
fi

# Configure (keep the generator of an existing build folder) and build.
gen=()
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then gen=(-G Ninja); fi
cmake -S . -B "$BUILD_DIR" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DORB_BUILD_BENCH=ON >&2
cmake --build "$BUILD_DIR" --target orbifold_bench orbifold orbifold_e2e_bench -j "$JOBS" >&2
if grep -q "orbifold_cgal_peer" "$BUILD_DIR"/CMakeFiles/TargetDirectories.txt 2>/dev/null; then
  cmake --build "$BUILD_DIR" --target orbifold_cgal_peer -j "$JOBS" >&2
fi
BENCH="$BUILD_DIR/bin/orbifold_bench"

sizes="10000,40000,160000,650000"
[ "$quick" = 1 ] && sizes="10000,40000"
[ "$large" = 1 ] && sizes="$sizes,2600000"
args=(--sizes "$sizes" --group "$GROUP" --repeat "$repeat")
e2e_args=(--sizes "$sizes" --group "$GROUP" --repeat "$(( repeat > 3 ? repeat : 3 ))")
[ "$cgal" = 0 ] && e2e_args+=(--cgal off)
[ "$study" = 1 ] && args+=(--study)
[ "$cgal" = 0 ] && args+=(--cgal off)

# Shared meshes: cones from MANIFEST.tsv notes ("cones (1-based) a b c"), else chosen automatically.
if [ "$quick" = 0 ] && [ -d "$SHARED/meshes" ]; then
  manifest="$SHARED/meshes/MANIFEST.tsv"
  for m in armadillo.obj max_map.off julius_map.off david_50k.off; do
    f="$SHARED/meshes/$m"
    [ -f "$f" ] || continue
    args+=(--mesh "$f")
    e2e_args+=(--mesh "$f")
    cones=""
    if [ -f "$manifest" ]; then
      note="$(awk -F'\t' -v m="$m" '$1 == m { print $5 }' "$manifest")"
      one_based="$(printf '%s\n' "$note" | sed -n 's/.*cones (1-based) \([0-9][0-9 ]*\).*/\1/p' | awk '{print $1, $2, $3}')"
      if [ -n "$one_based" ] && [ "$GROUP" = 442 ]; then
        cones="$(printf '%s\n' $one_based | awk '{printf "%s%d", (NR > 1 ? "," : ""), $1 - 1}')"
      fi
    fi
    [ -n "$cones" ] && args+=(--cones "$cones") && e2e_args+=(--cones "$cones")
    echo "bench.sh: $m cones: ${cones:-auto}" >&2
  done
fi

mkdir -p results/bench
out="results/bench/bench-$(date +%Y%m%d-%H%M%S).json"
stamp="$(date +%Y%m%d-%H%M%S)"
if [ "$stages" = 1 ]; then
  "$BENCH" "${args[@]}" --json "$out" "${extra[@]}"
  echo "bench.sh: JSON in $out" >&2
fi
if [ "$e2e" = 1 ]; then
  e2e_out="results/bench/e2e-$stamp.json"
  echo "bench.sh: end to end (orbifold embed vs CGAL peer), load: $(uptime)" >&2
  "$BUILD_DIR/bin/orbifold_e2e_bench" "${e2e_args[@]}" --json "$e2e_out"
  echo "bench.sh: end-to-end JSON in $e2e_out" >&2
fi
