#!/usr/bin/env bash
# Installs the Debian 12 packages orbifold needs (idempotent; only missing packages are installed).
set -euo pipefail
PKGS=(build-essential cmake ninja-build pkg-config git
      libeigen3-dev libsuitesparse-dev libopenblas0-pthread libopenblas-pthread-dev
      nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
      libceres-dev libspectra-dev libcairo2-dev libcli11-dev zlib1g-dev
      python3-dev python3-numpy python3-pytest python3-matplotlib pybind11-dev
      parallel)  # GNU parallel: the sharded-sweep check of CI (scripts/sweep_shards.sh)
# --sanitizers also brings clang and its sanitizer/libFuzzer runtimes (CI, scripts/fuzz.sh).
if [ "${1:-}" = "--sanitizers" ]; then PKGS+=(clang libclang-rt-14-dev); fi
# --browser brings headless Chromium (scripts/check_results_page.sh, the results-page check).
if [ "${1:-}" = "--browser" ]; then PKGS+=(chromium); fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
