#!/usr/bin/env bash
# Results-page check (CI): runs a small folder of experiments (generated meshes only, so it needs
# no shared data) with `orbifold run FOLDER`, then loads the page in headless Chromium: the page
# must load, every image on it must decode (the page's own load check, read from the DOM), and a
# screenshot is written. Usage: scripts/check_results_page.sh [BUILD_DIR] (default build; the
# orbifold binary must be built). Output in BUILD_DIR/results_page_check/.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
ORB="$BUILD/bin/orbifold"
[ -x "$ORB" ] || { echo "check_results_page: $ORB not built" >&2; exit 1; }
bash scripts/install_deps.sh --browser
BROWSER="$(command -v chromium || command -v chromium-browser || true)"
[ -n "$BROWSER" ] || { echo "check_results_page: chromium not found" >&2; exit 1; }

WORK="$(cd "$BUILD" && pwd)/results_page_check"
rm -rf "$WORK"
mkdir -p "$WORK/configs"
cat > "$WORK/configs/sphere_442.json" <<'JSON'
{"name": "sphere_442", "description": "A generated bumpy sphere onto 442 and 2222 (CI subset of the paper page).",
 "paper": {"figure": "CI sphere", "title": "generated sphere onto 442 and 2222",
           "numbers": [{"what": "flipped faces", "paper": 0, "ours": "442/summary.json:flipped_faces"}]},
 "mesh": {"generator": "bumpy_blob", "params": {"subdivisions": 3, "amplitude": 0.3}},
 "outputs": {"tiling": true, "svg": false, "image_width": 500},
 "runs": [{"name": "442", "group": "442"}, {"name": "2222", "group": "2222"}]}
JSON
cat > "$WORK/configs/torus_o.json" <<'JSON'
{"name": "torus_o", "description": "A generated torus onto o (the tiling copies must show).",
 "paper": {"figure": "CI torus"},
 "mesh": {"generator": "torus", "params": {"n": 24, "m": 12}},
 "outputs": {"tiling": true, "svg": false, "image_width": 500},
 "runs": [{"name": "o", "group": "o"}]}
JSON
"$ORB" run "$WORK/configs" --out "$WORK/page"
PAGE="$WORK/page/index.html"
[ -s "$PAGE" ] || { echo "check_results_page: $PAGE missing" >&2; exit 1; }
N_IMG=$(grep -o '<img ' "$PAGE" | wc -l)
[ "$N_IMG" -gt 0 ] || { echo "check_results_page: no image on the page" >&2; exit 1; }

FLAGS=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run --allow-file-access-from-files
       --user-data-dir="$WORK/chromium-profile")
timeout 120 "$BROWSER" "${FLAGS[@]}" --virtual-time-budget=15000 --dump-dom "file://$PAGE" > "$WORK/dom.html" 2> "$WORK/chromium.log" || true
OK=$(grep -o 'data-images-ok="[0-9]*/[0-9]*"' "$WORK/dom.html" | head -1 | sed 's/.*="\(.*\)"/\1/')
if [ "$OK" != "$N_IMG/$N_IMG" ]; then
  echo "check_results_page: images decoded in Chromium: '${OK:-none}', expected $N_IMG/$N_IMG" >&2
  grep -o 'data-images-missing="[^"]*"' "$WORK/dom.html" >&2 || tail -5 "$WORK/chromium.log" >&2
  exit 1
fi
timeout 120 "$BROWSER" "${FLAGS[@]}" --hide-scrollbars --window-size=1400,2400 --virtual-time-budget=15000 \
  --screenshot="$WORK/screenshot.png" "file://$PAGE" >> "$WORK/chromium.log" 2>&1 || true
[ -s "$WORK/screenshot.png" ] || { echo "check_results_page: no screenshot written" >&2; tail -5 "$WORK/chromium.log" >&2; exit 1; }
echo "check_results_page: ok ($N_IMG images decoded; screenshot $WORK/screenshot.png)"
