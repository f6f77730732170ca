#!/usr/bin/env bash
# Installs orbifold into a temporary prefix and builds and runs an external CMake project against
# it (find_package(orbifold) + orbifold::orbifold, compiling examples/embed_mesh.cpp), as a user
# of the library would; when the Python module is built, imports it from the prefix and embeds. Usage: scripts/test_install.sh [BUILD_DIR]   (default build/; built if needed)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
if [[ ! -f "$build/build.ninja" ]]; then bash scripts/build.sh; fi
cmake --build "$build" -j "${JOBS:-2}" > /dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
# The installed package must not point back into the source or build tree.
if grep -rqF -e "$PWD/" "$tmp/prefix/lib/cmake/orbifold"; then
  echo "test_install: the installed package config refers to the source tree:" >&2
  grep -rnF -e "$PWD/" "$tmp/prefix/lib/cmake/orbifold" >&2
  exit 1
fi
mkdir "$tmp/app"
cp examples/embed_mesh.cpp "$tmp/app/"
want_version=$(sed -n 's/^project(orbifold VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
cat > "$tmp/app/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.20)
project(orbifold_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(orbifold ${want_version} EXACT REQUIRED)
message(STATUS "found orbifold \${orbifold_VERSION}")
add_executable(app embed_mesh.cpp)
target_link_libraries(app PRIVATE orbifold::orbifold)
CMAKE
cmake -S "$tmp/app" -B "$tmp/app/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  > "$tmp/app.configure.log" || { cat "$tmp/app.configure.log" >&2; exit 1; }
grep -q "found orbifold $want_version" "$tmp/app.configure.log"
cmake --build "$tmp/app/build" > "$tmp/app.build.log" || { cat "$tmp/app.build.log" >&2; exit 1; }
out=$("$tmp/app/build/app")
echo "$out"
grep -q "^442: ok, " <<< "$out"

cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
if [[ "$(cache ORB_PYTHON)" == "ON" ]]; then
  py=$(cache ORB_PYTHON_EXECUTABLE)
  pydir="$tmp/prefix/$(cache ORB_PYTHON_INSTALL_DIR)"
  # From an empty folder with only the prefix on the path: nothing of the build tree is imported.
  (cd "$tmp" && PYTHONPATH="$pydir" PYTHONDONTWRITEBYTECODE=1 ORB_PREFIX="$tmp/prefix" "$py" - <<'PY'
import os
import orbifold
assert orbifold.__file__.startswith(os.environ["ORB_PREFIX"] + "/"), orbifold.__file__
V, F = orbifold.generate("bumpy_blob", subdivisions=3)
r = orbifold.embed(V, F, group="442")
assert r.status == "ok" and r.uv.shape[1] == 2, r.message
print(f"python: orbifold {orbifold.__version__} from the prefix: {r.group} {r.status}, mean distortion {r.distortion_mean:.4f}")
PY
  )
  echo "test_install: the Python module imports from the prefix and embeds"
fi
echo "test_install: orbifold $want_version installed to a prefix, external project built and ran"
