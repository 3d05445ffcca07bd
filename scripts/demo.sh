#!/usr/bin/env bash
# Builds Quad_mesh_processing (Release) and runs the main job on the embedded
# default model (fandisk from CGAL's data set): `qmp remesh` with no argument
# remeshes it into about 5,000 feature-aligned quads (seed 4.5), writes
# ./fandisk-quad.off and ./fandisk-quad.json and prints the report.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
source "$here/setup.sh"
build="${QMP_BUILD_DIR:-$root/build}"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DQMP_BUILD_BENCHMARKS=OFF "${QMP_CMAKE_LAUNCHER[@]}"
cmake --build "$build" -j "$QMP_JOBS" --target qmp

data="$(sed -n 's/^QMP_CGAL_DATA_DIR:PATH=//p' "$build/CMakeCache.txt")"
model="$data/meshes/fandisk.off"
[ -f "$model" ] || { echo "demo: default model $model not found (libcgal-demo)" >&2; exit 1; }

"$build/bin/qmp" remesh --json
echo "demo: wrote $(pwd)/fandisk-quad.off and $(pwd)/fandisk-quad.json" >&2
