#!/usr/bin/env bash
# Fuzzes the mesh readers: builds fuzz/ with clang (libFuzzer, -fsanitize=fuzzer,address,undefined)
# into build-fuzz, writes a seed corpus of tiny valid meshes, and runs each fuzzer for SECONDS
# seconds (default 30). Findings (crash-*, timeout-*, oom-*) go to build-fuzz/artifacts/<format>/;
# the grown corpus stays in build-fuzz/corpus/<format>/ for the next run.
# Usage: scripts/fuzz.sh [seconds]          (JOBS=n sets the build parallelism, default 2)
# Reproduce a finding: build-fuzz/fuzz/fuzz_ply build-fuzz/artifacts/ply/crash-...
set -euo pipefail
SECS="${1:-30}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
B="$ROOT/build-fuzz"
bash "$ROOT/scripts/install_deps.sh" --sanitizers
FORMATS=(obj off ply)

cmake -S "$ROOT" -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DORB_FUZZ=ON -DORB_BUILD_TESTS=OFF -DORB_BUILD_BENCH=OFF >/dev/null
cmake --build "$B" --target fuzz_obj fuzz_off fuzz_ply -j"${JOBS:-2}"

# ---- seed corpus: tiny valid meshes in every form the readers accept
S="$B/seeds"
rm -rf "$S"
mkdir -p "$S/obj" "$S/off" "$S/ply"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' >"$S/obj/tet.obj"
printf '# quads, comments, texture and normal indices\r\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\ng a\ns 1\nf 1/1/1 2/2/1 3/3/1 4/1/1\nf -4//1 -2//1 -1//1\n' >"$S/obj/quad.obj"
printf 'v +1.5e-3 -2E+2 .5\nv 1e308 -1e-320 0\nv 3 2 1 0.5 0.5 0.5\nf 1 2 3 # end\n' >"$S/obj/numbers.obj"
printf 'OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$S/off/tet.off"
printf '# comment\nOFF 5 2 0\n0 0 0\n1 0 0\n1 1 0 # c\n0 1 0\n\n2 2 0\n4 0 1 2 3\n3 1 4 2 255 0 0\n' >"$S/off/mixed.off"
printf 'COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n' >"$S/off/coff.off"
HDR='element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
printf "ply\nformat ascii 1.0\ncomment c\n${HDR}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" >"$S/ply/ascii.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nelement face 1\nproperty list int uint vertex_index\nproperty int flag\nelement edge 1\nproperty list ushort int ends\nend_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2 7\n2 0 1\n' >"$S/ply/ascii_extra.ply"
# binary little endian: floats 0 and 1, uchar count 3, int indices 0 1 2
V_LE='\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x80\x3f\x00\x00\x00\x00'
F_LE='\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00'
printf "ply\nformat binary_little_endian 1.0\n${HDR}${V_LE}${F_LE}" >"$S/ply/binary_le.ply"
V_BE='\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00'
F_BE='\x03\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x02'
printf "ply\nformat binary_big_endian 1.0\n${HDR}${V_BE}${F_BE}" >"$S/ply/binary_be.ply"

# ---- run
status=0
for fmt in "${FORMATS[@]}"; do
  mkdir -p "$B/corpus/$fmt" "$B/artifacts/$fmt"
  echo "== fuzz_$fmt for ${SECS}s"
  set +e
  "$B/fuzz/fuzz_$fmt" "$B/corpus/$fmt" "$S/$fmt" -dict="$ROOT/fuzz/$fmt.dict" \
    -max_total_time="$SECS" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$B/artifacts/$fmt/" -print_final_stats=1 >"$B/fuzz_$fmt.log" 2>&1
  rc=$?
  set -e
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+ +DONE" "$B/fuzz_$fmt.log" || true
  if [ $rc -ne 0 ]; then
    echo "fuzz_$fmt: FAILED (exit $rc), see $B/fuzz_$fmt.log and $B/artifacts/$fmt/"
    grep -E "ERROR|SUMMARY|fuzz invariant|terminate|what\(\)" "$B/fuzz_$fmt.log" | head -5 || true
    status=1
  else
    echo "fuzz_$fmt: no findings"
  fi
done
exit $status
