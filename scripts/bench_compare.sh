#!/usr/bin/env bash
# Before/after speed of two orbifold_bench binaries in one run: ROUNDS rounds, each running both
# binaries one after the other (the order alternates between rounds, so drift in the machine's load
# hits both), then per size the ratio after/before of the stage total, the end-to-end time and the
# re-solve fraction: median and range over the rounds.
#   scripts/bench_compare.sh BEFORE_BENCH AFTER_BENCH [ROUNDS] [-- bench options]
# default bench options: --sizes 40000,160000 --repeat 2 --cgal off
set -euo pipefail
before=${1:?usage: bench_compare.sh BEFORE_BENCH AFTER_BENCH [ROUNDS] [-- bench options]}
after=${2:?usage: bench_compare.sh BEFORE_BENCH AFTER_BENCH [ROUNDS] [-- bench options]}
shift 2
rounds=3
if [[ $# -gt 0 && $1 != "--" ]]; then rounds=$1; shift; fi
[[ $# -gt 0 && $1 == "--" ]] && shift
opts=("$@")
[[ ${#opts[@]} -eq 0 ]] && opts=(--sizes 40000,160000 --repeat 2 --cgal off)
# BENCH_COMPARE_KEEP=DIR keeps every bench JSON there (otherwise a temporary folder, removed).
if [[ -n ${BENCH_COMPARE_KEEP:-} ]]; then work=$BENCH_COMPARE_KEEP; mkdir -p "$work"
else work=$(mktemp -d "${TMPDIR:-/tmp}/bench_compare.XXXXXX"); trap 'rm -rf "$work"' EXIT; fi
for r in $(seq 1 "$rounds"); do
  if (( r % 2 )); then order=(before after); else order=(after before); fi
  for which in "${order[@]}"; do
    bin=$before; [[ $which == after ]] && bin=$after
    echo "round $r/$rounds: $which" >&2
    "$bin" "${opts[@]}" --json "$work/$which.$r.json" > /dev/null 2> "$work/$which.$r.log" ||
      { cat "$work/$which.$r.log" >&2; exit 1; }
  done
done
python3 - "$work" "$rounds" <<'EOF'
import json, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
def load(which, r):
    return {c["label"]: c for c in json.load(open(f"{work}/{which}.{r}.json"))["cases"]}
runs = [(load("before", r), load("after", r)) for r in range(1, rounds + 1)]
st = lambda *k: (lambda c: sum(c["stages"][x] for x in k))
metrics = [("total", st("total")), ("end-to-end", st("end_to_end")),
           ("setup (validate..factorize)", st("validate", "cut", "weights", "assemble", "analyze", "factorize")),
           ("solve", st("solve")), ("shape fix + measure", st("shape_fix", "measure")),
           ("re-solve wall", lambda c: c["resolve"]["wall"])]
print(f"{rounds} rounds, before/after alternating; ratio = after / before (< 1: faster)\n")
print("| case | V | metric | before s (median) | after s (median) | ratio median | ratio min..max | re-solve frac before / after |")
print("|---|---:|---|---:|---:|---:|---|---|")
for label in runs[0][0]:
    v = runs[0][0][label]["vertices"]
    fb = statistics.median(b[label]["resolve"]["fraction"] for b, _ in runs)
    fa = statistics.median(a[label]["resolve"]["fraction"] for _, a in runs)
    for name, get in metrics:
        bs = [get(b[label]) for b, _ in runs]
        as_ = [get(a[label]) for _, a in runs]
        ratios = [x / y for x, y in zip(as_, bs)]
        print(f"| {label} | {v} | {name} | {statistics.median(bs):.3f} | {statistics.median(as_):.3f} | "
              f"{statistics.median(ratios):.3f} | {min(ratios):.3f}..{max(ratios):.3f} | {fb:.3f} / {fa:.3f} |")
EOF
